package lagrange.view;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import lagrange.animation.AnimationStatus;
import lagrange.animation.Keyframe;
import lagrange.mode.Decimals;
import lagrange.plot.ProbeValues;
import lagrange.samples.FunctionSamples;
import lagrange.samples.SampledPolynomial;
import lagrange.window.Layout;
import org.junit.jupiter.api.Test;

/**
 * A wide window outside the lesson never leaves the column empty (issue 27, item 4): at
 * 1280 x 720 the column beside the stage shows what explains each mode (the plot's weights at
 * t* without the pyramid, the animation's keyframes, the samples' figures) with the models' own
 * figures, each text whole in the column and none cut, NaN or infinite; each panel draws no
 * lower than its height says, nor leaves its last line empty. 'h' leaves the mode's panels out
 * and one line says how to bring them back; a square window's band is as it was.
 */
class ModePanelsBesideTest {

    private static final int WIDTH = 1280;
    private static final int HEIGHT = 720;

    private final OpenerTest models = new OpenerTest();

    private Frame.Content content(int mode, boolean hidden) {
        return new Frame.Content(models.views.get(mode), mode, 4, "", List.of(), "", hidden);
    }

    /** The texts drawn in the column of a 1280 x 720 frame, after checking that each lies whole in it and is not cut. */
    private List<String> column(Frame.Content content) {
        return column(content, WIDTH, HEIGHT);
    }

    private List<String> column(Frame.Content content, int width, int height) {
        DrawnScene drawn = DrawnScene.of(content, width, height);
        Layout layout = new Frame(Offscreen.HEADER, Offscreen.FONTS).layout(drawn, content);
        assertTrue(layout.wide());
        List<String> texts = new ArrayList<>();
        for (DrawnScene.Text text : drawn.texts) {
            if (text.left() < layout.columnX()) {
                continue;
            }
            double right = layout.columnX() + (layout.columnWidth() - Column.GAP) * layout.columnScale();
            assertTrue(text.right() <= right + 0.5, "\"" + text.text() + "\" reaches past the column");
            assertTrue(text.bottom() <= height, "\"" + text.text() + "\" below the window");
            assertFalse(text.text().contains(TextFit.ELLIPSIS), "\"" + text.text() + "\" is cut to fit");
            assertFalse(text.text().contains("NaN") || text.text().contains("Infinity"), text.text());
            texts.add(text.text());
        }
        return texts;
    }

    private static boolean has(List<String> texts, String part) {
        return texts.stream().anyMatch(t -> t.contains(part));
    }

    @Test
    void thePlotWithoutThePyramidShowsTheWeightsAtTheProbe() {
        models.plot.hover(300, 300);
        models.plot.key('3', 0, 0);
        List<String> texts = column(content(0, false));
        ProbeValues values = models.plot.pyramid().atProbe();
        assertTrue(has(texts, "Lagrange's form at t* = 300"), texts.toString());
        for (int i = 0; i < values.n(); i++) {
            assertTrue(texts.contains(values.weightText(i)), "w" + i + " = " + values.weightText(i) + " in " + texts);
            assertTrue(texts.contains(values.nodeText(i)), "t" + i);
        }
        assertTrue(has(texts, "= " + values.valueText(values.n() - 1, 0)), "P(t*), the pyramid's apex");
        models.plot.key('v', 0, 0);
        List<String> pyramid = column(content(0, false));
        assertFalse(has(pyramid, "Lagrange's form"), "with the pyramid, its own weights row says it");
        assertTrue(has(pyramid, "Neville's pyramid at t* = 300"));
    }

    @Test
    void thePlotWithTwoPointsOnOneTSaysThereIsNoPolynomial() {
        models.plot.key('1', 0, 0);
        models.plot.press(models.plot.t(1), models.plot.y(1));
        models.plot.drag(models.plot.t(2), models.plot.y(1));
        models.plot.release();
        List<String> texts = column(content(0, false));
        assertTrue(has(texts, "no polynomial"), texts.toString());
    }

    @Test
    void theAnimationShowsEveryKeyframeAndTheTime() {
        List<String> empty = column(content(2, false));
        assertTrue(has(empty, "No keyframes yet") && has(empty, "click the drawing"), empty.toString());
        for (int[] at : new int[][] {{100, 200}, {250, 350}, {400, 150}}) {
            models.animation.press(at[0], at[1]);
            models.animation.release();
        }
        models.animation.key('a', 0, 0); // the selected, the last added, a turn more
        List<String> texts = column(content(2, false));
        assertTrue(has(texts, "3 keyframes: global polynomial"), texts.toString());
        assertTrue(has(texts, "now t = " + AnimationStatus.seconds(models.animation.time())), texts.toString());
        List<Keyframe> keyframes = models.animation.keyframes();
        for (Keyframe k : keyframes) {
            assertTrue(texts.contains(Decimals.fixed(k.time(), 2)), "time " + k.time());
            assertTrue(texts.contains("(" + Decimals.fixed(k.x(), 0) + ", " + Decimals.fixed(k.y(), 0) + ")"), texts.toString());
            assertTrue(texts.contains(Decimals.fixed(k.degrees(), 0) + "\u00b0"), texts.toString());
        }
        assertTrue(texts.contains("105\u00b0"), "the third keyframe's 90 degrees, turned 15 more");
    }

    @Test
    void theSamplesShowTheirFigures() {
        List<String> texts = column(content(3, false));
        SampledPolynomial p = models.samples.polynomial();
        assertTrue(has(texts, "max |P(x) - f(x)| = " + FunctionSamples.figure(p.maxError()) + " at x = "), texts.toString());
        assertTrue(has(texts, "Lebesgue constant " + FunctionSamples.figure(p.lebesgue())));
        assertTrue(has(texts, "11 equispaced nodes"));
        assertTrue(has(texts, "1.92"), "the README's figure for Runge at 11 equispaced nodes");
    }

    @Test
    void hLeavesTheModesPanelsOutAndSaysHowToShowThem() {
        for (int mode : new int[] {0, 2, 3}) {
            List<String> shown = column(content(mode, false));
            List<String> hidden = column(content(mode, true));
            assertFalse(shown.contains(HiddenPanelsHint.TEXT), "mode " + mode + ": shown, no hint");
            assertEquals(List.of(HiddenPanelsHint.TEXT), hidden, "mode " + mode + ": the hint alone");
        }
    }

    @Test
    void hiddenTheLessonsCaptionStaysAndASquareWindowsBandIsAsItWas() {
        models.plot.key('v', 0, 0);
        Panel caption = new MessagePanel("a lesson's caption", Offscreen.FONTS.text);
        Frame frame = new Frame(Offscreen.HEADER, Offscreen.FONTS);
        Frame.Content hidden = new Frame.Content(models.views.get(0), 0, 4, "", List.of(caption), "", true);
        DrawnScene wide = new DrawnScene(WIDTH, HEIGHT);
        List<Panel> panels = frame.panels(wide, hidden, true);
        assertEquals(2, panels.size());
        assertEquals(caption, panels.get(0), "the lesson's panel first, as always");
        assertTrue(panels.get(1) instanceof HiddenPanelsHint);
        DrawnScene square = new DrawnScene(600, 600);
        assertEquals(models.views.get(0).panels(false).size(), frame.panels(square, hidden, false).size() - 1,
                "below the stage the caption and the pyramid, hidden or not");
    }

    /** Each mode's panel beside the stage draws its last line within its height, and no lower. */
    @Test
    void eachPanelDrawsWithinItsHeight() {
        models.samples.key('.', 0, 0);
        for (int[] at : new int[][] {{100, 200}, {250, 350}}) {
            models.animation.press(at[0], at[1]);
            models.animation.release();
        }
        for (int mode : new int[] {0, 2, 3}) {
            for (Panel panel : models.views.get(mode).panels(true)) {
                DrawnScene drawn = new DrawnScene(600, 600);
                float width = 400 - 2 * Column.GAP;
                float height = panel.height(drawn, width);
                drawn.texts.clear();
                panel.draw(drawn, Column.GAP, Column.GAP, width);
                float bottom = (float) drawn.texts.stream().mapToDouble(DrawnScene.Text::bottom).max().orElse(0);
                assertTrue(bottom <= Column.GAP + height, mode + ": drawn to " + bottom + ", height " + height);
                assertTrue(bottom >= Column.GAP + height - 2 * 17, mode + ": " + bottom + " leaves a line empty of " + height);
            }
        }
    }

    /**
     * In the narrowest wide window (1.3 times wider than tall: a column of 400 units) with the
     * longest figures a user can make (ten points, ten keyframes turned and grown, 40 nodes
     * with a dragged sample) no text is cut.
     */
    @Test
    void theNarrowestWideWindowCutsNoFigure() {
        for (int t = 20; models.plot.count() < 10; t += 57) {
            models.plot.key('.', t, 130 + models.plot.count() * 37);
        }
        for (int k = 0; k < 10; k++) {
            models.animation.press(60 + 50 * k, 150 + 25 * k);
            models.animation.release();
            for (int turn = 0; turn < 30; turn++) {
                models.animation.key('A', 0, 0);
            }
        }
        for (int n = 11; n < FunctionSamples.MAX_NODES; n++) {
            models.samples.key('.', 0, 0);
        }
        models.samples.press(models.samples.frame().pixelX(models.samples.polynomial().node(0)),
                models.samples.frame().pixelY(models.samples.function(), models.samples.polynomial().datum(0)));
        models.samples.drag(0, 200);
        models.samples.release();
        assertEquals(1, models.samples.dragged());
        List<String> plot = column(content(0, false), 1300, 1000);
        assertEquals(10, plot.stream().filter(t -> t.matches("P\\d")).count(), "ten rows: " + plot);
        List<String> keyframes = column(content(2, false), 1300, 1000);
        assertTrue(keyframes.contains("10 keyframes: global polynomial"), keyframes.toString());
        assertTrue(has(column(content(3, false), 1300, 1000), "1 sample dragged off f"));
    }

    /** While a lesson page's answer is the weights, the plot's rows keep them back, as the pyramid's do, and the height stays. */
    @Test
    void theWeightsWaitForEnterWhereTheyAreAPagesAnswer() {
        models.plot.hover(300, 300);
        Panel weights = models.views.get(0).panels(true).get(0);
        Panel withheld = weights.withoutWeights();
        DrawnScene drawn = new DrawnScene(600, 600);
        assertEquals(weights.height(drawn, 384), withheld.height(drawn, 384), "nothing moves on ENTER");
        withheld.draw(drawn, 0, 0, 384);
        List<String> texts = drawn.texts.stream().map(DrawnScene.Text::text).toList();
        ProbeValues values = models.plot.pyramid().atProbe();
        for (int i = 0; i < values.n(); i++) {
            assertFalse(texts.contains(values.weightText(i)), "w" + i + " kept back: " + texts);
        }
        assertTrue(texts.contains("the weights: the page's answer, ENTER shows them"), texts.toString());
    }
}
