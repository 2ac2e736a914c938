package lagrange.view.curve;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import lagrange.curve.SubdivisionCurve;
import lagrange.sketch.Sketch;
import lagrange.view.Header;
import lagrange.view.Offscreen;
import lagrange.window.Layout;
import org.junit.jupiter.api.Test;
import processing.core.PGraphics;

/** What the curve mode's status and help lines say, and that they fit the window. */
class SubdivisionCurveStatusTest {

    private final SubdivisionCurve curve = new SubdivisionCurve(Layout.STAGE, Layout.STAGE);
    private final SubdivisionCurveView view = new SubdivisionCurveView(curve, Offscreen.FONTS);
    /** The header's margins on either side and the author's picture at the right. */
    private static final int STATUS_WIDTH = Layout.STAGE - 10 - Header.PICTURE_WIDTH - 10 - 10;

    private void click(double x, double y) {
        curve.press(x, y);
        curve.release();
    }

    @Test
    void onePointIsOnePoint() {
        click(100, 100);
        assertTrue(view.status().contains("   1 point, 1 on the curve"), view.status());
        click(200, 100);
        assertTrue(view.status().contains("   2 points, 9 on the curve"), view.status());
    }

    @Test
    void theStatusSaysWhichTValuesTheLecturesCurveHas() {
        click(100, 100);
        click(200, 300);
        assertTrue(view.status().endsWith("on the curve   chordal t"), view.status());
        curve.key('u', 0, 0);
        assertTrue(view.status().endsWith("   centripetal t"), view.status());
        curve.key('u', 0, 0);
        assertTrue(view.status().endsWith("   uniform t"), view.status());
    }

    @Test
    void theStatusSaysWhileTheGlobalPolynomialSwingsOut() {
        for (int i = 0; i < 8; i++) {
            click(50 + 70 * i, i % 2 == 0 ? 150 : 450);
        }
        assertFalse(view.status().contains("global"), "hidden, nothing is said");
        curve.key('g', 0, 0);
        assertTrue(view.status().endsWith("chordal t\nglobal swings out"), view.status());
        curve.key('g', 0, 0);
        assertFalse(view.status().contains("global"), view.status());
    }

    @Test
    void theHelpIsTwoLinesThatFitTheWindowAndLeaveSnapAndTabToTheHeader() {
        String[] lines = curve.help().split("\n");
        assertEquals(2, lines.length);
        PGraphics g = Offscreen.canvas();
        g.beginDraw();
        Offscreen.on(g).textFont(Offscreen.FONTS.text);
        for (String line : lines) {
            assertTrue(line.length() <= 95, line);
            assertTrue(g.textWidth(line) <= Layout.STAGE - 2 * 10, "fits: " + line);
        }
        assertFalse(curve.help().contains("snap"), curve.help());
        assertFalse(curve.help().contains("TAB"), curve.help());
        for (String key : new String[] {"u:", "j:", "[ / ]:", "g:", "r / R:", "BACKSPACE:", "SPACE:"}) {
            assertTrue(curve.help().contains(key), key);
        }
        // the status of six points with centripetal t fits left of the picture
        for (int[] c : new int[][] {{80, 470}, {150, 220}, {260, 330}, {360, 150}, {470, 300}, {540, 480}}) {
            click(c[0], c[1]);
        }
        curve.key('u', 0, 0);
        assertTrue(g.textWidth(view.status()) <= STATUS_WIDTH, g.textWidth(view.status()) + ": " + view.status());
        // with 30 points at the highest level (7425 on the curve) and centripetal t, the longest
        // name, it still fits one line left of the picture, and the note that the global
        // polynomial swings out goes on the line below
        for (int i = 0; i < 24; i++) {
            click(45 + 21 * i, i % 2 == 0 ? 135 : 455);
        }
        curve.key('g', 0, 0);
        while (curve.levels() < lagrange.Subdivision.MAX_LEVELS) {
            curve.key('R', 0, 0);
        }
        String[] status = view.status().split("\n");
        assertEquals("level 8 of 8   30 points, 7425 on the curve   centripetal t", status[0]);
        assertEquals("global swings out", status[1]);
        assertTrue(g.textWidth(status[0]) <= STATUS_WIDTH, g.textWidth(status[0]) + ": " + status[0]);
        // the message that it swings out fits one line of the window
        assertTrue(g.textWidth(curve.message()) <= Layout.STAGE - 2 * 10, curve.message());
        g.endDraw();
    }
}
