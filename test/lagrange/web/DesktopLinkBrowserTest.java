package lagrange.web;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import lagrange.files.StateLink;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/**
 * The lecture's practice problem 4 by a link, in a 600 x 600 page: its red curve where the
 * desktop's picture of the same file has it (test/data/desktop-before/, drawn by the window's
 * views at 600 x 600), column by column across the plot.
 */
class DesktopLinkBrowserTest {

    private static final Path DESKTOP = Path.of("test/data/desktop-before/example-5-practice-4-cubic-subdivision-600x600.png");
    private static WebPage page;

    @BeforeAll
    static void start() throws IOException {
        page = WebPage.start(600, 700, 1);
    }

    @AfterAll
    static void stop() throws IOException {
        if (page != null) {
            page.close();
        }
    }

    @Test
    void practiceFoursRedCurveIsWhereTheDesktopDrawsIt() throws IOException {
        String json = Files.readString(Path.of("data/examples/5-practice-4-cubic-subdivision.json"), StandardCharsets.UTF_8);
        page.open("#" + StateLink.encode(json));
        page.fitViewport(600, 600);
        assertTrue(page.message().startsWith("opened the link: Practice problem 4"), page.message());
        page.type("z"); // a key of no use clears the message, as the desktop's picture has none
        assertEquals("", page.message());
        BufferedImage browser = page.canvasPixels();
        BufferedImage desktop = ImageIO.read(DESKTOP.toFile());
        ImageIO.write(browser, "png", Path.of("target", "practice-4-in-the-browser-600x600.png").toFile()); // to look at beside the desktop's
        assertEquals(desktop.getWidth(), browser.getWidth());
        assertEquals(desktop.getHeight(), browser.getHeight());
        int compared = 0;
        for (int x = 5; x < desktop.getWidth() - 5; x += 5) {
            int desktopY = topmostRed(desktop, x);
            if (desktopY < 0) {
                continue; // the curve is off the drawing area here, or under a disk
            }
            assertTrue(redNear(browser, x, desktopY), "column " + x + ": the desktop's red at " + desktopY + ", none in the page within 2 pixels");
            compared++;
        }
        assertTrue(compared > 50, "the red curve across the plot: " + compared + " columns");
    }

    /** Whether the picture has a red pixel within two of (x, y). */
    private static boolean redNear(BufferedImage picture, int x, int y) {
        for (int dx = -2; dx <= 2; dx++) {
            for (int dy = -2; dy <= 2; dy++) {
                if (red(picture.getRGB(x + dx, y + dy))) {
                    return true;
                }
            }
        }
        return false;
    }

    private static boolean red(int rgb) {
        return (rgb >> 16 & 0xFF) > 200 && (rgb >> 8 & 0xFF) < 80 && (rgb & 0xFF) < 80;
    }

    /** The first red pixel from the top of column x in the plot (under the header), or -1. */
    private static int topmostRed(BufferedImage picture, int x) {
        for (int y = 125; y < picture.getHeight(); y++) {
            if (red(picture.getRGB(x, y))) {
                return y;
            }
        }
        return -1;
    }
}
