package lagrange.view;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import lagrange.window.Layout;
import org.junit.jupiter.api.Test;

/**
 * Labels keep a margin from the window's and the column's edges (issue 27, item 5): projectors
 * cut a little at each edge, and a label against the divider reads as one word with the column.
 * Today "0.0 s" stood 1 pixel from the left edge and "3.0 s" touched the divider. On every
 * lesson page and every example, at 600 x 600 and 1920 x 1080, every text drawn keeps
 * {@link TextRules#MARGIN} window pixels from the window's left and right edges and from the divider.
 */
class EdgeMarginTest {

    private static void check(String scene, Frame.Content content, List<String> problems) {
        for (int[] size : new int[][] {{600, 600}, {1920, 1080}}) {
            DrawnScene drawn = DrawnScene.of(content, size[0], size[1]);
            Layout layout = new Frame(Offscreen.HEADER, Offscreen.FONTS).layout(drawn, content);
            List<Float> edges = new ArrayList<>(List.of(0f, (float) size[0]));
            if (layout.wide()) {
                edges.add((float) layout.columnX());
            }
            problems.addAll(TextRules.clearOfEdges(scene + " at " + size[0] + " x " + size[1], drawn.texts, drawn.disks, edges));
        }
    }

    @Test
    void everyTextKeepsItsMarginOnEveryLessonPageAndExample() {
        List<String> problems = new ArrayList<>();
        new ShownPages().eachLessonPage(page -> {
            page.presenter.toggleReveal();
            check(page.presenter.title(), page.content(), problems);
        });
        ShownPages.eachExample((name, content) -> check(name, content, problems));
        assertTrue(problems.isEmpty(), problems.size() + " texts too close to an edge:\n" + String.join("\n", problems));
    }
}
