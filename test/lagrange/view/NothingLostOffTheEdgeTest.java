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

    /** What is wrong with one frame, "" when nothing. */
    static String problems(String scene, Frame.Content content) {
        DrawnScene drawn = DrawnScene.of(content, SIDE, SIDE);
        List<String> problems = new ArrayList<>(TextRules.wholeAndLargeEnough(scene, drawn.texts, SIDE, SIDE));
        problems.addAll(TextRules.hiddenOnlyWhereMoreFollows(scene, drawn.texts));
        Frame frame = new Frame(Offscreen.HEADER, Offscreen.FONTS);
        Layout layout = frame.layout(drawn, content);
        // the panels' heights and the gaps between them; the gap below the last one may fall outside
        float needed = Column.height(drawn, frame.panels(drawn, content, layout.wide()), (float) layout.columnWidth())
                - Column.GAP;
        boolean noted = TextRules.saysMoreFollows(drawn.texts);
        if (needed > layout.columnHeight() + 1e-3 != noted) {
            problems.add(scene + ": the column needs " + needed + " of " + layout.columnHeight() + " units, "
                    + (noted ? "yet says more follows" : "and does not say that more follows"));
        }
        return String.join("\n", problems);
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
