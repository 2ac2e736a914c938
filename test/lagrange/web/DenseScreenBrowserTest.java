package lagrange.web;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.util.List;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/**
 * On a screen of two device pixels a CSS pixel the canvas has twice the pixels each way and
 * draws at them: a 2-unit stroke is about 4 device pixels wide, not 2 pixels scaled up.
 */
class DenseScreenBrowserTest {

    private static WebPage page;

    @BeforeAll
    static void start() throws IOException {
        page = WebPage.start(800, 600, 2);
        page.open("?reference");
    }

    @AfterAll
    static void stop() throws IOException {
        if (page != null) {
            page.close();
        }
    }

    @Test
    void theCanvasHasTwiceThePixelsEachWay() {
        List<Double> sizes = page.numbers("var c = document.getElementById('stage');"
                + " return [c.width, c.height, c.clientWidth, c.clientHeight, window.devicePixelRatio];");
        assertEquals(2, sizes.get(4), "the screen's ratio");
        assertEquals(2 * sizes.get(2), sizes.get(0), "device pixels across");
        assertEquals(2 * sizes.get(3), sizes.get(1), "device pixels down");
    }

    @Test
    void aStrokeIsDrawnAtTheDevicePixels() throws IOException {
        List<Double> size = page.numbers("return [document.documentElement.clientWidth, document.documentElement.clientHeight];");
        double scale = 2 * Math.min(size.get(0), size.get(1)) / 600; // device pixels a unit
        double left = (2 * size.get(0) - 600 * scale) / 2;
        double top = (2 * size.get(1) - 600 * scale) / 2;
        BufferedImage pixels = page.canvasPixels();
        // down through the top of disk 2's rim, at (200, 190): the run of green pixels is the stroke
        int x = (int) Math.round(left + scale * 200);
        int green = 0;
        for (int y = (int) (top + scale * 180); y < top + scale * 196; y++) {
            int rgb = pixels.getRGB(x, y);
            green += (rgb >> 8 & 0xFF) > 200 && (rgb >> 16 & 0xFF) < 100 ? 1 : 0;
        }
        double expected = 2 * scale; // the stroke's 2 units
        assertTrue(green >= expected - 2 && green <= expected + 1, "the rim is " + green + " device pixels deep, about " + expected);
    }
}
