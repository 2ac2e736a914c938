package lagrange.sketch;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.File;
import java.util.ArrayList;
import java.util.List;
import lagrange.lesson.Lesson;
import lagrange.view.DrawnScene;
import lagrange.view.TextRules;
import org.junit.jupiter.api.Test;

/**
 * A dot never sits on a label (issue 27, item 9), in the real window: the lesson walked forward
 * with PAGE DOWN in the default 600 x 600 window, then back with PAGE UP in a wide one
 * (1280 x 720). In each snapshot no disk of the SVG lies on the probe's label "t* = 200, held"
 * (the rule of ProbeLabelClearTest), and in the JPEG no pixel inside the label has the colour of
 * a dot at t*: on the key idea's page B(t*)'s blue dot covered the label's "0" before.
 */
class ProbeLabelClearWindowTest {

    /** The page whose dots at t* (G, B and R) stand closest to the label: it must be among those checked. */
    private static final String KEY_IDEA = "The key idea for n = 3";

    private final List<String> problems = new ArrayList<>();
    private final List<String> keyIdeaChecked = new ArrayList<>();

    @Test
    void noDotLiesOnTheProbesLabelOnAnyLessonPageAtEitherSize() throws Exception {
        int pages = Lesson.pagesIn(new File("data", "lesson")).size();
        try (RealWindow window = new RealWindow("--lesson")) {
            for (int page = 1; page <= pages; page++) {
                if (page > 1) {
                    window.keyInPlace("Next");
                }
                check(WindowSnap.take(window), page, 600);
            }
            window.resize(1280, 720);
            for (int page = pages; page >= 1; page--) {
                if (page < pages) {
                    window.keyInPlace("Prior");
                }
                check(WindowSnap.take(window), page, 1280);
            }
        }
        assertTrue(problems.isEmpty(), problems.size() + " problems:\n" + String.join("\n", problems));
        assertEquals(2, keyIdeaChecked.size(), "the key idea's page, with its label and dots at t*, at both sizes: "
                + keyIdeaChecked);
    }

    private void check(WindowSnap snap, int page, int width) {
        assertEquals(page, snap.data().getJSONObject("lesson").getInt("page"), snap.scene() + ": the keys reached the window");
        assertEquals(width, snap.picture().getWidth(), snap.scene());
        SnapshotSvg svg = snap.svg();
        problems.addAll(TextRules.probeLabelClear(snap.scene(), svg.texts, svg.diskBoxes()));
        for (DrawnScene.Text label : TextRules.probeLabels(svg.texts)) {
            List<SnapshotSvg.Disk> onTheProbe = svg.disks.stream().filter(d -> isColoured(d.fill())
                    && Math.abs((d.box().left() + d.box().right()) / 2 - (label.left() + label.right()) / 2) < 1).toList();
            for (SnapshotSvg.Disk dot : onTheProbe) {
                if (snap.shows(label, dot.fill())) {
                    problems.add(snap.scene() + ": the window shows the colour of the dot at ("
                            + dot.box().left() + ", " + dot.box().top() + ") inside \"" + label.text() + "\"");
                }
            }
            if (KEY_IDEA.equals(snap.data().getString("title")) && onTheProbe.size() >= 3) {
                keyIdeaChecked.add(snap.scene());
            }
        }
    }

    /** A dot at t* has a colour of its own; a point is white, its number black, the probe's line grey. */
    private static boolean isColoured(int rgb) {
        int r = rgb >> 16 & 0xFF;
        int g = rgb >> 8 & 0xFF;
        int b = rgb & 0xFF;
        return Math.max(r, Math.max(g, b)) - Math.min(r, Math.min(g, b)) > 100;
    }
}
