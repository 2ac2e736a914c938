package lagrange.sketch;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.File;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import lagrange.lesson.Lesson;
import lagrange.view.DrawnScene;
import lagrange.view.TextRules;
import org.junit.jupiter.api.Test;

/**
 * Labels keep a margin from the window's and the column's edges (issue 27, item 5), in the real
 * window: the lesson walked with its answers shown in a wide window (1280 x 720, the column
 * beside the stage), then every example opened with 'o' in the default 600 x 600. In each
 * snapshot every text shown keeps {@link TextRules#MARGIN} pixels from the window's sides and the
 * divider (the rule of EdgeMarginTest). The timeline's end times, "0.0 s" 1 px from the left edge
 * and "3.0 s" against the divider before, are looked up in the JPEG too: no text's ink between
 * them and the edge they face, within the margin.
 */
class EdgeMarginWindowTest {

    private static final int EXAMPLES = new File("data/examples").listFiles((d, n) -> n.endsWith(".json")).length;
    /** The timeline's labels at its ends, as the animation draws them. */
    private static final String END_TIME = "\\d+\\.\\d s";
    /** Darker than any ground the views paint, and than the divider's rule (#c0c0c0). */
    private static final int INK = 140;

    private final List<String> problems = new ArrayList<>();
    private final List<String> endTimesChecked = new ArrayList<>();

    @Test
    void everyTextKeepsItsMarginOnEveryLessonPageAndExampleInTheWindow() throws Exception {
        int pages = Lesson.pagesIn(new File("data", "lesson")).size();
        try (RealWindow window = new RealWindow("--lesson", "--size=1280x720")) {
            for (int page = 1; page <= pages; page++) {
                if (page > 1) {
                    window.keyInPlace("Next");
                }
                window.keyInPlace("Return"); // as EdgeMarginTest: the answers shown, where a page has one
                check(WindowSnap.take(window), 1280, 720);
            }
            window.keyInPlace("l");
            window.resize(600, 600);
            for (int example = 0; example < EXAMPLES; example++) {
                window.keyInPlace("o");
                check(WindowSnap.take(window), 600, 600);
            }
        }
        assertTrue(problems.isEmpty(), problems.size() + " texts too close to an edge:\n" + String.join("\n", problems));
        // the animation's pages (3) and examples (2): at both sizes, the end times were there to check
        assertTrue(endTimesChecked.stream().anyMatch(s -> s.contains("1280 x 720"))
                && endTimesChecked.stream().anyMatch(s -> s.contains("600 x 600")), "end times checked: " + endTimesChecked);
    }

    private void check(WindowSnap snap, int width, int height) {
        assertEquals(width, snap.picture().getWidth(), snap.scene());
        assertEquals(height, snap.picture().getHeight(), snap.scene());
        List<Float> edges = snap.edges();
        problems.addAll(TextRules.clearOfEdges(snap.scene(), snap.svg().texts, snap.svg().diskBoxes(), edges));
        problems.addAll(snap.unseenTexts());
        for (DrawnScene.Text label : snap.svg().texts) {
            if (label.text().matches(END_TIME) && TextRules.isShown(label)) {
                endTimesChecked.add(snap.scene() + " \"" + label.text() + "\"");
                for (float edge : edges) {
                    inkNear(snap, label, edge);
                }
            }
        }
    }

    /** Text ink within the margin between {@code label} and {@code edge}, in the label's rows, if the label faces that edge from near. */
    private void inkNear(WindowSnap snap, DrawnScene.Text label, float edge) {
        boolean leftOfIt = label.right() <= edge;
        float gap = leftOfIt ? edge - label.right() : label.left() - edge;
        if (gap > 3 * TextRules.MARGIN) {
            return; // far from it: the SVG's rule has said all
        }
        BufferedImage picture = snap.picture();
        // from the edge (the divider's own rule left out) to the margin's width in from it
        int from = Math.round(leftOfIt ? edge - TextRules.MARGIN : edge + 2);
        int to = Math.round(leftOfIt ? edge - 2 : edge + TextRules.MARGIN);
        for (int y = Math.max(0, (int) label.top()); y < Math.min(picture.getHeight(), label.bottom()); y++) {
            for (int x = Math.max(0, from); x <= Math.min(picture.getWidth() - 1, to); x++) {
                int rgb = picture.getRGB(x, y);
                if (Math.max(rgb >> 16 & 0xFF, Math.max(rgb >> 8 & 0xFF, rgb & 0xFF)) < INK) {
                    problems.add(String.format(Locale.ROOT, "%s: ink at (%d, %d), within %.0f px of the edge at x = %.0f,"
                            + " beside \"%s\"", snap.scene(), x, y, TextRules.MARGIN, edge, label.text()));
                    return;
                }
            }
        }
    }
}
