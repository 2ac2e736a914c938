package lagrange.view;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import lagrange.plot.FunctionPlot;
import lagrange.window.Layout;
import org.junit.jupiter.api.Test;

/**
 * In the default 600 x 600 window nothing is lost off the bottom (issue 27, item 2): on every
 * lesson page (its answer hidden and shown), with the pyramid and with each explanation, every
 * line of text is drawn whole inside the window or not at all, none smaller than 11 pixels, and
 * where the column has no room for all its panels its last line says so.
 */
class NothingLostOffTheEdgeTest {

    private static final int SIDE = 600;
    private static final float SMALLEST_PIXELS = 11;
    /** Java2D's text boxes are whole pixels; a box may reach this far past an edge it rests on. */
    private static final float SLACK = 0.5f;

    /** What is wrong with one frame, "" when nothing. */
    static String problems(String scene, Frame.Content content) {
        DrawnScene drawn = DrawnScene.of(content, SIDE, SIDE);
        List<String> problems = new ArrayList<>();
        for (DrawnScene.Text text : drawn.texts) {
            float[] clip = text.clip();
            if (!isShown(text)) {
                continue;
            }
            boolean whole = text.top() >= Math.max(0, clip[1]) - SLACK && text.bottom() <= Math.min(SIDE, clip[3]) + SLACK
                    && text.left() >= Math.max(0, clip[0]) - SLACK && text.right() <= Math.min(SIDE, clip[2]) + SLACK;
            if (!whole) {
                problems.add(scene + ": \"" + text.text() + "\" cut at " + box(text) + ", clip " + java.util.Arrays.toString(clip));
            }
            if (text.pixels() < SMALLEST_PIXELS - 1e-3) {
                problems.add(scene + ": \"" + text.text() + "\" at " + text.pixels() + " px");
            }
        }
        for (DrawnScene.Text more : drawn.textsWith("More below")) {
            for (DrawnScene.Text text : drawn.texts) {
                if (text != more && isShown(text) && text.overlaps(more.left(), more.top(), more.right(), more.bottom())) {
                    problems.add(scene + ": \"" + text.text() + "\" lies under the line that says more follows");
                }
            }
        }
        Frame frame = new Frame(Offscreen.HEADER, Offscreen.FONTS);
        Layout layout = frame.layout(drawn, content);
        // the panels' heights and the gaps between them; the gap below the last one may fall outside
        float needed = Column.height(drawn, frame.panels(drawn, content, layout.wide()), (float) layout.columnWidth())
                - Column.GAP;
        boolean noted = drawn.texts.stream().anyMatch(t -> t.text().startsWith("More below"));
        if (needed > layout.columnHeight() + 1e-3 != noted) {
            problems.add(scene + ": the column needs " + needed + " of " + layout.columnHeight() + " units, "
                    + (noted ? "yet says more follows" : "and does not say that more follows"));
        }
        return String.join("\n", problems);
    }

    /** Whether any of the text lies inside the clip it was drawn in, and it is not blank. */
    private static boolean isShown(DrawnScene.Text text) {
        float[] clip = text.clip();
        return !text.text().isBlank() && text.right() > clip[0] && text.left() < clip[2] && text.bottom() > clip[1]
                && text.top() < clip[3];
    }

    private static String box(DrawnScene.Text text) {
        return String.format(java.util.Locale.ROOT, "(%.1f, %.1f)-(%.1f, %.1f)", text.left(), text.top(), text.right(),
                text.bottom());
    }

    @Test
    void everyLessonPageShowsItsTextWholeOrSaysThatMoreFollows() {
        List<String> problems = new ArrayList<>();
        int pages = new ShownPages().eachLessonPage(page -> {
            for (String state : new String[] {"before ENTER", "after ENTER"}) {
                String found = problems(page.presenter.title() + ", " + state, page.content());
                if (!found.isEmpty()) {
                    problems.add(found);
                }
                page.presenter.toggleReveal();
            }
        });
        assertEquals(21, pages);
        assertTrue(problems.isEmpty(), String.join("\n", problems));
    }

    @Test
    void thePyramidAndEveryExplanationShowWholeOrSayThatMoreFollows() {
        List<String> problems = new ArrayList<>();
        for (int points : new int[] {5, FunctionPlot.MAX_CONSTRAINTS}) {
            FunctionPlot plot = new FunctionPlot(Layout.STAGE, Layout.STAGE);
            for (int t = 50; plot.count() < points; t += 500 / points) {
                plot.key('.', t, 250 + (plot.count() % 3) * 40);
            }
            plot.key('v', 0, 0);
            plot.hover(300, 300);
            View view = new lagrange.view.plot.FunctionPlotView(plot, Offscreen.FONTS);
            for (int explanation = 0; explanation < 5; explanation++) {
                String found = problems(points + " points, " + plot.explanations().shown(),
                        new Frame.Content(view, 0, 4, "", List.of()));
                if (!found.isEmpty()) {
                    problems.add(found);
                }
                plot.key('e', 0, 0);
            }
        }
        assertTrue(problems.isEmpty(), String.join("\n", problems));
    }
}
