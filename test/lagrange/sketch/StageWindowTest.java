package lagrange.sketch;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import lagrange.window.Layout;
import org.junit.jupiter.api.Test;
import processing.data.JSONArray;
import processing.data.JSONObject;

/** The stage in a real window of any size: the window and picture have the size asked for, a click lands where it appears, a resize rescales. */
class StageWindowTest {

    @Test
    void theDefaultWindowIsSixHundredSquareWithTheStageAtOnePixelAUnit() throws Exception {
        try (RealWindow window = new RealWindow()) {
            window.key("p");
            JSONObject data = RealWindow.json(window.awaitPicture("P000.json"));
            BufferedImage picture = RealWindow.image(window.awaitPicture("P000.jpg"));
            assertEquals(600, picture.getWidth());
            assertEquals(600, picture.getHeight());
            JSONObject view = data.getJSONObject("view");
            assertEquals(0, view.getDouble("x"));
            assertEquals(0, view.getDouble("y"));
            assertEquals(1, view.getDouble("scale"));
        }
    }

    @Test
    void aSizedWindowTakesAClickWhereItAppearsAndAResizeRescalesTheNextFrame() throws Exception {
        try (RealWindow window = new RealWindow("--size=1280x720")) {
            window.key("Tab"); // the curve mode: a click adds a point there
            Layout layout = Layout.of(1280, 720, 0);
            int x = (int) Math.round(layout.stageX() + 300 * layout.scale());
            int y = (int) Math.round(layout.stageY() + 300 * layout.scale());
            window.click(x, y);
            window.keyInPlace("p");
            JSONObject data = RealWindow.json(window.awaitPicture("P000.json"));
            BufferedImage picture = RealWindow.image(window.awaitPicture("P000.jpg"));
            assertEquals(1280, picture.getWidth());
            assertEquals(720, picture.getHeight());
            assertEquals(1.2, data.getJSONObject("view").getDouble("scale"), 1e-12, "720 / 600");
            JSONArray points = data.getJSONArray("points");
            assertEquals(1, points.size());
            // the pointer is on whole window pixels: a stage point within half a pixel of (300, 300)
            double half = 0.5 / layout.scale();
            assertEquals(300, points.getJSONObject(0).getDouble("x"), half);
            assertEquals(300, points.getJSONObject(0).getDouble("y"), half);

            window.resize(900, 900);
            window.keyInPlace("p");
            JSONObject resized = RealWindow.json(window.awaitPicture("P001.json"));
            BufferedImage again = RealWindow.image(window.awaitPicture("P001.jpg"));
            assertEquals(900, again.getWidth());
            assertEquals(900, again.getHeight());
            Layout square = RealWindow.curveLayout(900, 900);
            assertTrue(square.hasColumn() && square.scale() < 1.5, "the curve mode's legend keeps its band below the stage");
            assertEquals(square.scale(), resized.getJSONObject("view").getDouble("scale"), 1e-12,
                    "a square window of 900: (900 less the legend's band) / 600");
            assertEquals(points.toString(), resized.getJSONArray("points").toString(), "the points stay in stage units");
        }
    }
}
