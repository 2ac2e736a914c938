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
 * {@link #MARGIN} window pixels from the window's left and right edges and from the divider.
 */
class EdgeMarginTest {

    /** The header's own margin, 8 units, less the pixel Java2D's text boxes may round by. */
    static final float MARGIN = 6;

    /** A point's number, centred on its disk: it stands where the point is, which is the user's to place. */
    private static boolean onADisk(DrawnScene.Text text, DrawnScene drawn) {
        float x = (text.left() + text.right()) / 2;
        float y = (text.top() + text.bottom()) / 2;
        return drawn.disks.stream().anyMatch(d -> x > d.left() && x < d.right() && y > d.top() && y < d.bottom());
    }

    private static void check(String scene, Frame.Content content, List<String> problems) {
        for (int[] size : new int[][] {{600, 600}, {1920, 1080}}) {
            DrawnScene drawn = DrawnScene.of(content, size[0], size[1]);
            Frame frame = new Frame(Offscreen.HEADER, Offscreen.FONTS);
            Layout layout = frame.layout(drawn, content);
            for (DrawnScene.Text text : drawn.texts) {
                float[] clip = text.clip();
                if (text.text().isBlank() || text.right() <= clip[0] || text.left() >= clip[2]
                        || text.bottom() <= clip[1] || text.top() >= clip[3] || onADisk(text, drawn)) {
                    continue;
                }
                List<Float> edges = new ArrayList<>(List.of(0f, (float) size[0]));
                if (layout.wide()) {
                    edges.add((float) layout.columnX());
                }
                for (float edge : edges) {
                    float gap = Math.max(text.left() - edge, edge - text.right()); // negative: across it
                    if (gap < MARGIN) {
                        problems.add(String.format(java.util.Locale.ROOT, "%s at %d x %d: \"%s\" %.1f px from the edge at x = %.0f",
                                scene, size[0], size[1], text.text(), gap, edge));
                    }
                }
            }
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
