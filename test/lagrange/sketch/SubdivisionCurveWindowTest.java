package lagrange.sketch;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import lagrange.Subdivision;
import lagrange.view.curve.SubdivisionCurveView;
import lagrange.window.Layout;
import org.junit.jupiter.api.Test;
import processing.data.JSONArray;
import processing.data.JSONObject;

class SubdivisionCurveWindowTest {

    private static final int[][] CLICKS = {{100, 450}, {180, 200}, {300, 380}, {420, 180}, {520, 430}};

    @Test
    void fiveClicksAndTwoMoreRoundsSnapASmoothCurveThroughTheClicks() throws Exception {
        try (RealWindow window = new RealWindow()) {
            window.key("Tab");
            Layout layout = RealWindow.curveLayout(Sketch.SIZE, Sketch.SIZE);
            for (int[] click : CLICKS) {
                window.clickOnStage(layout, click[0], click[1]);
            }
            window.key("shift+r");
            window.key("shift+r");
            window.key("p");

            JSONObject data = RealWindow.json(window.awaitPicture("P000.json"));
            BufferedImage image = RealWindow.image(window.awaitPicture("P000.jpg"));
            assertEquals("curve by subdivision", data.getString("mode"));
            assertEquals(5, data.getInt("levels"));
            JSONArray points = data.getJSONArray("points");
            double[][] clicked = new double[points.size()][];
            for (int i = 0; i < clicked.length; i++) {
                JSONObject p = points.getJSONObject(i);
                clicked[i] = new double[] {p.getDouble("x"), p.getDouble("y")};
                // the nearest window pixel: within half a pixel, in stage units
                assertEquals(CLICKS[i][0], clicked[i][0], 0.5 / layout.scale());
                assertEquals(CLICKS[i][1], clicked[i][1], 0.5 / layout.scale());
            }
            // the refined curve is drawn where Subdivision puts it: check points between the clicks
            double[][] refined = Subdivision.refine(clicked, 5);
            int checked = 0;
            for (int k = 16; k < refined.length; k += 32) {
                int[] at = RealWindow.inPicture(data, refined[k][0], refined[k][1]);
                assertTrue(Pixels.near(image::getRGB, image.getWidth(), image.getHeight(), at[0], at[1], 2,
                        SubdivisionCurveView.CURVE_COLOUR, Pixels.TOLERANCE), "curve at refined point " + k);
                checked++;
            }
            assertEquals(CLICKS.length - 1, checked);
        }
    }
}
