package lagrange.sketch;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import lagrange.Subdivision;
import lagrange.curve.Scheme;
import lagrange.curve.SubdivisionCurve;
import lagrange.view.Geometry;
import lagrange.view.Header;
import lagrange.view.NumberedDisk;
import lagrange.view.curve.SubdivisionCurveView;
import lagrange.window.Layout;
import org.junit.jupiter.api.Test;
import processing.data.JSONArray;
import processing.data.JSONObject;

/** The curve mode's three curves in the real window: keys 'u', 'j', ']', 'g', then a snap. */
class CurveSchemesWindowTest {

    private static final int[][] CLICKS = {{80, 470}, {150, 220}, {260, 330}, {360, 150}, {470, 300}, {540, 480}};
    /** Farther than this from every other curve, a curve's pixel can only be its own colour. */
    private static final double APART = 8;

    @Test
    void sixClicksAndTheSchemeKeysSnapThreeCurvesInTheirColours() throws Exception {
        try (RealWindow window = new RealWindow()) {
            window.key("Tab");
            Layout layout = RealWindow.curveLayout(Sketch.SIZE, Sketch.SIZE);
            for (int[] click : CLICKS) {
                window.clickOnStage(layout, click[0], click[1]);
            }
            window.key("u");
            window.key("j");
            window.key("bracketright");
            window.key("g");
            window.key("p");

            JSONObject data = RealWindow.json(window.awaitPicture("P000.json"));
            BufferedImage image = RealWindow.image(window.awaitPicture("P000.jpg"));
            assertEquals("curve by subdivision", data.getString("mode"));
            assertEquals("centripetal", data.getString("parametrization"));
            assertTrue(data.getJSONObject("jSpline").getBoolean("shown"));
            assertEquals(0.75, data.getJSONObject("jSpline").getDouble("s"));
            assertTrue(data.getBoolean("global"));
            assertEquals(CLICKS.length, data.getJSONArray("points").size());

            // the same curves, from a model given the same points and keys
            SubdivisionCurve model = new SubdivisionCurve(Header.freeArea(Sketch.SIZE, Sketch.SIZE, NumberedDisk.DIAMETER / 2));
            JSONArray clicked = data.getJSONArray("points"); // where the clicks landed, to half a pixel
            for (int i = 0; i < clicked.size(); i++) {
                model.press(clicked.getJSONObject(i).getDouble("x"), clicked.getJSONObject(i).getDouble("y"));
                model.release();
            }
            for (char key : "uj]g".toCharArray()) {
                model.key(key, 0, 0);
            }
            assertEquals(Subdivision.Parametrization.CENTRIPETAL, model.settings().parametrization());
            assertFalse(data.hasKey("catmullRom"), "Catmull-Rom hidden: no field");
            for (Scheme scheme : Scheme.values()) {
                if (!model.settings().shows(scheme)) {
                    continue;
                }
                int checked = 0;
                double[][] points = model.curves().points(scheme);
                for (int k = 1; k < points.length; k += 2) {
                    int x = (int) Math.round(points[k][0]);
                    int y = (int) Math.round(points[k][1]);
                    if (!clear(model, scheme, points[k], x, y)) {
                        continue;
                    }
                    int[] at = RealWindow.inPicture(data, points[k][0], points[k][1]);
                    assertTrue(Pixels.near(image::getRGB, image.getWidth(), image.getHeight(), at[0], at[1], 2,
                            SubdivisionCurveView.colour(scheme), Pixels.TOLERANCE), scheme + " at sample " + k);
                    checked++;
                }
                assertTrue(checked >= 5, scheme + ": only " + checked + " samples apart from the rest");
            }
        }
    }

    /** In the stage's drawing area, off the disks and every other curve (the legend is in the band below). */
    private static boolean clear(SubdivisionCurve model, Scheme scheme, double[] p, int x, int y) {
        if (y < Header.TOP_BAND + 10 || y > 500 || x < 10 || x > Sketch.SIZE - 10) {
            return false;
        }
        for (int[] c : CLICKS) {
            if (Math.hypot(c[0] - x, c[1] - y) < NumberedDisk.DIAMETER) {
                return false;
            }
        }
        for (Scheme other : Scheme.values()) {
            if (other != scheme && model.settings().shows(other)) {
                double[][] drawn = model.curves().points(other);
                for (int k = 1; k < drawn.length; k++) {
                    if (Geometry.toSegment(p, drawn[k - 1], drawn[k]) < APART) {
                        return false;
                    }
                }
            }
        }
        assertFalse(Double.isNaN(p[0]));
        return true;
    }

}
