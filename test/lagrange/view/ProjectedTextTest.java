package lagrange.view;

import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.geom.AffineTransform;
import java.io.File;
import java.util.ArrayList;
import java.util.List;
import lagrange.lesson.Lesson;
import lagrange.plot.FunctionPlot;
import lagrange.sketch.ProcessingCanvas;
import lagrange.view.plot.FunctionPlotView;
import lagrange.view.plot.PyramidPanel;
import lagrange.window.Layout;
import org.junit.jupiter.api.Test;
import processing.awt.PGraphicsJava2D;
import processing.core.PFont;

/**
 * "With --present on a 1920 x 1080 screen, the body text is at least 24 physical pixels high and
 * the pyramid's at least 18": every text the frames draw is recorded with its face's size times
 * the window pixels a unit is drawn at, through the whole lesson and the plot's pyramid and
 * explanations, in the window --present gives on such a screen.
 */
class ProjectedTextTest {

    /** What --present gives on a 1920 x 1080 screen: a window of its size, the wide layout. */
    private static final int WIDTH = 1920;
    private static final int HEIGHT = 1080;
    private static final double BODY_PIXELS = 24;
    private static final double TABLE_PIXELS = 18;

    /** One text drawn: its face, its size in units, and the window pixels a unit was drawn at. */
    private record Drawn(String text, PFont font, double size, double scale) {

        double pixels() {
            return size * scale;
        }
    }

    /** A canvas that records every line of text it draws. */
    private static final class Recording extends PGraphicsJava2D {

        final List<Drawn> drawn = new ArrayList<>();

        Recording() {
            setParent(Offscreen.APPLET);
            setPrimary(false);
            setSize(WIDTH, HEIGHT);
        }

        @Override
        protected void textLineImpl(char[] buffer, int start, int stop, float x, float y) {
            AffineTransform t = g2.getTransform();
            drawn.add(new Drawn(new String(buffer, start, stop - start), textFont, textSize,
                    Math.hypot(t.getScaleX(), t.getShearY())));
            super.textLineImpl(buffer, start, stop, x, y);
        }
    }

    private static List<Drawn> draw(Frame.Content content) {
        Recording g = new Recording();
        Frame frame = new Frame(Offscreen.HEADER, Offscreen.FONTS);
        g.beginDraw();
        frame.draw(Offscreen.on(g), frame.layout(Offscreen.on(g), content), content);
        g.endDraw();
        return g.drawn;
    }

    /** The faces that are tables and code rather than prose: the pyramid's and the lecture's code. */
    private static boolean isTable(PFont font) {
        return font == ProcessingCanvas.font(PyramidPanel.SMALL) || font == ProcessingCanvas.font(Offscreen.FONTS.code);
    }

    private static void assertReadable(List<Drawn> drawn, String where) {
        for (Drawn d : drawn) {
            if (d.text().isBlank() || d.font() == ProcessingCanvas.font(Offscreen.FONTS.small)) {
                continue; // the picture's box, only when there is no picture, is no body text
            }
            double least = isTable(d.font()) ? TABLE_PIXELS : BODY_PIXELS;
            assertTrue(d.pixels() >= least, where + ": \"" + d.text() + "\" is " + d.pixels() + " pixels high");
        }
    }

    @Test
    void everyPageOfTheLessonRevealedReadsFromTheBackOfTheHall() {
        OpenerTest fresh = new OpenerTest();
        Opener opener = new Opener(new File("target/none"), new File("target/none"), fresh.views);
        Presenter presenter = new Presenter(Offscreen.FONTS);
        Opener.Opened opened = presenter.start(Lesson.pagesIn(new File("data", "lesson")), "lesson", opener);
        boolean sawTable = false;
        int pages = 0;
        while (opened.view() >= 0) {
            presenter.toggleReveal();
            View view = fresh.views.get(opened.view());
            List<Drawn> drawn = draw(new Frame.Content(view, opened.view(), fresh.views.size(), "",
                    List.of(presenter.panel(view.mode())), presenter.line()));
            assertFalse(drawn.isEmpty(), presenter.line());
            assertReadable(drawn, presenter.line());
            sawTable |= drawn.stream().anyMatch(d -> isTable(d.font()));
            pages++;
            opened = presenter.step(1, opener);
        }
        assertTrue(pages >= 20, "the whole lesson: " + pages);
        assertTrue(sawTable, "some page shows the pyramid or the code");
    }

    @Test
    void thePyramidAndEveryExplanationOfTenPointsReadFromTheBackOfTheHall() {
        FunctionPlot plot = new FunctionPlot(Layout.STAGE, Layout.STAGE);
        for (int t = 50; plot.count() < FunctionPlot.MAX_CONSTRAINTS; t += 100) {
            plot.key('.', t, 250);
        }
        plot.key('v', 0, 0);
        plot.hover(300, 300);
        View view = new FunctionPlotView(plot, Offscreen.FONTS);
        for (int shown = 0; shown < 5; shown++) {
            List<Drawn> drawn = draw(new Frame.Content(view, 0, 4, "", List.of()));
            // under an explanation the ten points' pyramid may not fit: the column then says more follows
            assertTrue(shown > 0 || drawn.stream().anyMatch(d -> d.font() == ProcessingCanvas.font(PyramidPanel.SMALL)),
                    "the pyramid's table is drawn");
            assertReadable(drawn, plot.explanations().shown().toString());
            plot.key('e', 0, 0);
        }
    }
}
