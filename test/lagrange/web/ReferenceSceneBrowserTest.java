package lagrange.web;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Font;
import java.awt.font.FontRenderContext;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.util.List;
import lagrange.Neville;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.openqa.selenium.Dimension;
import org.openqa.selenium.interactions.Actions;

/**
 * The chain from the project's canvas to the browser's pixels, on the lecture's Part A drawn by
 * {@link ReferenceScene} through {@link BrowserCanvas}: its disks, its curve, its texts in the
 * bundled faces and the author's picture where the code puts them, a real pointer's drag moving
 * a point and its curve, and a resize followed.
 */
class ReferenceSceneBrowserTest {

    private static final int WIDTH = 900;
    private static final int HEIGHT = 700;
    private static WebPage page;

    @BeforeAll
    static void start() throws IOException {
        page = WebPage.start(WIDTH, HEIGHT, 1);
    }

    @AfterAll
    static void stop() throws IOException {
        if (page != null) {
            page.close();
        }
    }

    @BeforeEach
    void open() {
        page.driver.manage().window().setSize(new Dimension(WIDTH, HEIGHT));
        page.open("?reference");
    }

    @Test
    void theCanvasFillsTheWindowAtItsDevicePixels() {
        List<Double> sizes = page.numbers("var c = document.getElementById('stage');"
                + " return [c.width, c.height, document.documentElement.clientWidth, document.documentElement.clientHeight];");
        assertEquals(sizes.get(2), sizes.get(0), "canvas width");
        assertEquals(sizes.get(3), sizes.get(1), "canvas height");
    }

    @Test
    void drawsTheDisksTheCurveTheTextsAndTheFace() throws IOException {
        Placement at = placement();
        BufferedImage pixels = page.canvasPixels();
        double[] ts = {10, 100, 200, 400, 590};
        double[] ys = {500, 300, 200, 400, 300};
        for (int i = 0; i < ts.length; i++) {
            // the disk's white inside, beside its number; its rim in the curve's green
            assertColour(pixels, at.x(ts[i] + 4.5), at.y(ys[i] - 5.5), 0xFFFFFF, "inside disk " + i);
            assertGreen(pixels, at.x(ts[i]), at.y(ys[i] - 10), "rim of disk " + i);
        }
        for (double t : new double[] {50, 300, 500}) {
            double y = Neville.iterative(ts, ys, t);
            assertGreen(pixels, at.x(t), at.y(y), "the curve at t = " + t);
            assertColour(pixels, at.x(t), at.y(y - 15), 0xFFFFFF, "above the curve at t = " + t);
        }
        assertTrue(darkPixels(pixels, at, 10, 8, 150, 22) > 50, "the title, in black");
        assertTrue(darkPixels(pixels, at, 10, 580, 300, 594) > 200, "the help line, in black");
        // the placeholder's blue-grey, at the top right, where the code puts the face at half size
        int face = pixels.getRGB(at.x(600 - 66), at.y(25 + 5)) & 0xFFFFFF;
        assertTrue(Math.abs((face & 0xFF) - 0xEE) < 24 && Math.abs((face >> 16) - 0xDF) < 24, "the face's ground, not " + Integer.toHexString(face));
    }

    @Test
    void textIsInTheBundledFacesMeasuredAsJavaMeasuresThem() {
        @SuppressWarnings("unchecked")
        List<String> loaded = (List<String>) page.script("var out = []; document.fonts.forEach(function (f) {"
                + " if (f.status === 'loaded') { out.push(f.family.replace(/[\"']/g, '') + ' ' + f.weight); } }); return out;");
        assertTrue(loaded.containsAll(List.of("DejaVu Sans normal", "DejaVu Sans bold", "DejaVu Sans Mono normal")),
                "the page's three faces loaded: " + loaded);
        String line = "1 of 4 (TAB): function plot   p: snap  o: open  w: page  l: lesson, t* = 300";
        double browser = page.numbers("var c = document.createElement('canvas').getContext('2d');"
                + " c.font = \"14px 'DejaVu Sans'\"; return [c.measureText(arguments[0]).width];", line).get(0);
        double java = new Font("DejaVu Sans", Font.PLAIN, 14)
                .getStringBounds(line, new FontRenderContext(null, true, true)).getWidth();
        assertEquals(java, browser, 0.3, "a 75-character line's width, the browser's and Java's fractional one");
    }

    @Test
    void nothingIsFetchedFromTheNetwork() {
        @SuppressWarnings("unchecked")
        List<String> fetched = (List<String>) page.script(
                "return performance.getEntriesByType('resource').map(function (e) { return e.name; });");
        assertTrue(fetched.stream().allMatch(url -> url.startsWith("file:") || url.startsWith("data:")), "fetched: " + fetched);
    }

    @Test
    void aDragMovesThePointAndItsCurve() throws IOException {
        Placement at = placement();
        long before = page.frames();
        new Actions(page.driver)
                .moveToLocation(at.x(200), at.y(200)).clickAndHold()
                .moveToLocation(at.x(200), at.y(250)).moveToLocation(at.x(200), at.y(300))
                .release().perform();
        page.waitUntil("the frames of the drag", () -> page.frames() > before);
        page.waitForNextFrame();
        BufferedImage pixels = page.canvasPixels();
        double[] ts = {10, 100, 200, 400, 590};
        double[] ys = {500, 300, 300, 400, 300};
        assertColour(pixels, at.x(204.5), at.y(294.5), 0xFFFFFF, "point 2 at its new place");
        assertGreen(pixels, at.x(200), at.y(290), "the rim of point 2 at its new place");
        double y = Neville.iterative(ts, ys, 300);
        assertGreen(pixels, at.x(300), at.y(y), "the new curve at t = 300");
        assertColour(pixels, at.x(200), at.y(200), 0xFFFFFF, "where point 2 was");
    }

    @Test
    void aResizeIsFollowed() throws IOException {
        page.driver.manage().window().setSize(new Dimension(500, 800));
        page.waitUntil("the canvas at the new size", () -> page.numbers("var c = document.getElementById('stage');"
                + " return [c.width - document.documentElement.clientWidth];").get(0) == 0);
        page.waitForNextFrame();
        Placement at = placement();
        assertTrue(at.scale() < 1, "a window narrower than the stage scales it down: " + at.scale());
        assertColour(page.canvasPixels(), at.x(14.5), at.y(494.5), 0xFFFFFF, "inside disk 0");
        assertGreen(page.canvasPixels(), at.x(10), at.y(490), "the rim of disk 0");
    }

    /** Where the page puts the 600 x 600 scene: as large as fits, centred. */
    private static Placement placement() {
        List<Double> size = page.numbers(
                "return [document.documentElement.clientWidth, document.documentElement.clientHeight];");
        double scale = Math.min(size.get(0), size.get(1)) / 600;
        return new Placement(scale, (size.get(0) - 600 * scale) / 2, (size.get(1) - 600 * scale) / 2);
    }

    private record Placement(double scale, double left, double top) {
        int x(double sceneX) {
            return (int) Math.floor(left + scale * sceneX);
        }

        int y(double sceneY) {
            return (int) Math.floor(top + scale * sceneY);
        }
    }

    private static long darkPixels(BufferedImage pixels, Placement at, int x0, int y0, int x1, int y1) {
        long dark = 0;
        for (int x = at.x(x0); x < at.x(x1); x++) {
            for (int y = at.y(y0); y < at.y(y1); y++) {
                int rgb = pixels.getRGB(x, y);
                dark += ((rgb >> 16 & 0xFF) + (rgb >> 8 & 0xFF) + (rgb & 0xFF)) < 200 ? 1 : 0;
            }
        }
        return dark;
    }

    private static void assertColour(BufferedImage pixels, int x, int y, int rgb, String what) {
        assertEquals(Integer.toHexString(rgb), Integer.toHexString(pixels.getRGB(x, y) & 0xFFFFFF), what + " at (" + x + ", " + y + ")");
    }

    /** Green within a pixel either way: the 2-unit curve's antialiased edge is a lighter green. */
    private static void assertGreen(BufferedImage pixels, int x, int y, String what) {
        for (int dx = -1; dx <= 1; dx++) {
            for (int dy = -1; dy <= 1; dy++) {
                int rgb = pixels.getRGB(x + dx, y + dy);
                if ((rgb >> 8 & 0xFF) > 200 && (rgb >> 16 & 0xFF) < 120 && (rgb & 0xFF) < 120) {
                    return;
                }
            }
        }
        throw new AssertionError(what + ": no green pixel around (" + x + ", " + y + ")");
    }
}
