package lagrange.view.curve;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import lagrange.curve.SubdivisionCurve;
import lagrange.sketch.Pixels;
import lagrange.sketch.Sketch;
import lagrange.view.Offscreen;
import lagrange.window.Layout;
import org.junit.jupiter.api.Test;
import processing.core.PGraphics;
import processing.data.JSONObject;

class SubdivisionCurveViewTest {

    private static SubdivisionCurve curveThrough(int[][] clicks) {
        SubdivisionCurve curve = new SubdivisionCurve(Layout.STAGE, Layout.STAGE);
        for (int[] c : clicks) {
            curve.press(c[0], c[1]);
            curve.release();
        }
        return curve;
    }

    private static final int[][] CLICKS = {{100, 450}, {180, 200}, {300, 380}, {420, 180}, {520, 430}};

    @Test
    void theRefinedCurveTheControlPolygonAndTheDisksAreDrawn() {
        SubdivisionCurve curve = curveThrough(CLICKS);
        PGraphics g = Offscreen.render(new SubdivisionCurveView(curve, Offscreen.FONTS));
        double[][] refined = curve.refined();
        for (int k = 1; k < refined.length; k += 2) {
            int x = (int) Math.round(refined[k][0]);
            int y = (int) Math.round(refined[k][1]);
            if (Math.hypot(x - nearestClick(x, y)[0], y - nearestClick(x, y)[1]) > 12) {
                assertTrue(Offscreen.near(g, x, y, 1, SubdivisionCurveView.CURVE_COLOUR), "curve at " + k);
            }
        }
        for (int[] c : CLICKS) {
            assertTrue(Pixels.close(Offscreen.pixel(g, c[0] + 6, c[1] + 4), 0xFFFFFFFF, 10), "disk at a click");
            assertTrue(Offscreen.near(g, c[0], c[1] - 10, 1, 0xFF000000), "rim of a disk");
        }
        // the middle of the first edge of the control polygon, off the curve there
        int mx = (CLICKS[0][0] + CLICKS[1][0]) / 2;
        int my = (CLICKS[0][1] + CLICKS[1][1]) / 2;
        assertTrue(Offscreen.near(g, mx, my, 1, SubdivisionCurveView.POLYGON_COLOUR), "control polygon");
    }

    private static int[] nearestClick(int x, int y) {
        int[] best = CLICKS[0];
        for (int[] c : CLICKS) {
            if (Math.hypot(c[0] - x, c[1] - y) < Math.hypot(best[0] - x, best[1] - y)) {
                best = c;
            }
        }
        return best;
    }

    @Test
    void withNoPointsTheWindowStaysBlank() {
        PGraphics g = Offscreen.render(new SubdivisionCurveView(curveThrough(new int[0][]), Offscreen.FONTS));
        for (int y = 100; y < 550; y += 10) {
            for (int x = 0; x < 600; x += 10) {
                assertEquals(0xFFFFFFFF, Offscreen.pixel(g, x, y));
            }
        }
    }

    @Test
    void theSnapshotHoldsThePointsAndTheLevel() {
        SubdivisionCurve curve = curveThrough(CLICKS);
        curve.key('R', 0, 0);
        JSONObject json = JSONObject.parse(new SubdivisionCurveView(curve, Offscreen.FONTS).snapshot().toString());
        assertEquals("curve by subdivision", json.getString("mode"));
        assertEquals(4, json.getInt("levels"));
        assertEquals(5, json.getJSONArray("points").size());
        assertEquals(420, json.getJSONArray("points").getJSONObject(3).getDouble("x"));
        assertEquals(180, json.getJSONArray("points").getJSONObject(3).getDouble("y"));
    }
}
