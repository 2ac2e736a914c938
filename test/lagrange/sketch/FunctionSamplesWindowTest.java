package lagrange.sketch;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import lagrange.samples.FunctionSamples;
import lagrange.samples.SampledFunction;
import lagrange.view.OpenerTest;
import org.junit.jupiter.api.Test;
import processing.data.JSONObject;

/** In the real window: TAB to the fourth mode, Chebyshev's nodes, a sample dragged down, a snap. */
class FunctionSamplesWindowTest {

    @Test
    void aSampleDraggedAtChebyshevsNodesIsSnappedWithItsOffset() throws Exception {
        FunctionSamples model = new FunctionSamples(OpenerTest.area());
        model.key('c', 0, 0);
        int x = (int) Math.round(model.frame().pixelX(model.polynomial().node(5)));
        int y = (int) Math.round(model.frame().pixelY(SampledFunction.RUNGE, model.polynomial().datum(5)));
        try (RealWindow window = new RealWindow()) {
            window.key("Tab");
            window.key("Tab");
            window.key("Tab");
            window.key("c");
            window.drag(x, y, x, y + 40);
            window.key("p");
            BufferedImage picture = RealWindow.image(window.awaitPicture("P000.jpg"));
            JSONObject json = RealWindow.json(window.awaitPicture("P000.json"));
            assertEquals("function samples", json.getString("mode"));
            assertEquals("chebyshev", json.getString("nodes"));
            assertEquals("runge", json.getString("function"));
            assertEquals(11, json.getInt("n"));
            assertTrue(json.getJSONArray("offsets").getDouble(5) < -0.2, json.toString());
            assertEquals(0, json.getJSONArray("offsets").getDouble(4), 0);
            // the dragged sample's disk, white inside a black rim, 40 pixels down
            assertTrue(Pixels.close(picture.getRGB(x, y + 40), 0xFFFFFFFF, Pixels.TOLERANCE), "disk at the dragged sample");
            assertTrue(Pixels.near(picture::getRGB, picture.getWidth(), picture.getHeight(), x, y + 40 - 6, 1, 0xFF000000,
                    Pixels.TOLERANCE), "its rim");
        }
    }
}
