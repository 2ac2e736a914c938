package lagrange.view;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.File;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import javax.imageio.ImageIO;
import lagrange.draw.SvgCanvas;
import lagrange.page.Chromium;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import processing.awt.PGraphicsJava2D;

/**
 * A snapshot's vector picture is the window's frame: the SVG of the lecture's Part A with its
 * pyramid, rendered by chromium at the picture's size, has the window's red curve and its
 * constraints' white disks, rimmed in black, where the window has them (and no red where the window has none).
 */
class SvgSnapshotBrowserTest {

    private static final int SIZE = 600;
    /** How far apart the two renderers may place the same antialiased pixel of a stroke. */
    private static final int NEAR = 2;

    @TempDir
    Path folder;

    @Test
    void theSvgRenderedByChromiumShowsTheCurveAndTheDisksWhereTheWindowDoes() throws Exception {
        Chromium.require();
        OpenerTest fresh = new OpenerTest();
        new Opener(new File("target/none"), new File("target/none"), fresh.views)
                .open(new File("data/examples/4-practice-3-cubic-smoothing.json"));
        Frame.Content content = new Frame.Content(fresh.views.get(0), 0, 4, "", List.of());
        PGraphicsJava2D g = new PGraphicsJava2D();
        g.setParent(Offscreen.APPLET);
        g.setPrimary(false);
        g.smooth(4);
        g.setSize(SIZE, SIZE);
        Frame frame = new Frame(Offscreen.HEADER, Offscreen.FONTS);
        g.beginDraw();
        lagrange.window.Layout layout = frame.layout(Offscreen.on(g), content);
        frame.draw(Offscreen.on(g), layout, content);
        g.endDraw();
        g.loadPixels();
        SvgCanvas svg = new SvgCanvas(SIZE, SIZE, Offscreen.on(g));
        frame.draw(svg, layout, content);
        Path file = Files.writeString(folder.resolve("P000.svg"), svg.svg());
        Path png = folder.resolve("shown.png");
        Chromium.screenshot(file, SIZE, SIZE, png);
        BufferedImage shown = ImageIO.read(png.toFile());
        int[] window = g.pixels;
        assertAgree(window, shown, SvgSnapshotBrowserTest::red, "the curve's red");
        lagrange.plot.FunctionPlot plot = (lagrange.plot.FunctionPlot) fresh.views.get(0).mode();
        for (int i = 0; i < plot.n(); i++) {
            int x = (int) Math.round(layout.stageX() + layout.scale() * plot.t(i));
            int y = (int) Math.round(layout.stageY() + layout.scale() * plot.y(i));
            int rim = x + (int) Math.round(layout.scale() * NumberedDisk.DIAMETER / 2);
            assertTrue(ring(window[y * SIZE + rim - 1]) || ring(window[y * SIZE + rim]), "the window's disk " + i);
            assertTrue(near(rim, y, (px, py) -> ring(shown.getRGB(px, py))), "the SVG's disk " + i + " has its rim at " + rim);
            assertTrue(!red(shown.getRGB(x - 5, y - 5)) && (shown.getRGB(x - 5, y - 5) & 0xFF) > 200, "the SVG's disk " + i + " is white");
        }
    }

    private interface Colour {
        boolean is(int argb);
    }

    private static boolean red(int argb) {
        return (argb >> 16 & 0xFF) > 180 && (argb >> 8 & 0xFF) < 70 && (argb & 0xFF) < 70;
    }

    private static boolean ring(int argb) {
        return (argb >> 16 & 0xFF) < 40 && (argb >> 8 & 0xFF) < 40 && (argb & 0xFF) < 40;
    }

    /** Nearly every pixel of that colour in one picture has one within {@link #NEAR} in the other, both ways. */
    private static void assertAgree(int[] window, BufferedImage shown, Colour colour, String what) {
        int inWindow = 0;
        int missing = 0;
        int inShown = 0;
        int extra = 0;
        for (int y = 0; y < SIZE; y++) {
            for (int x = 0; x < SIZE; x++) {
                if (colour.is(window[y * SIZE + x])) {
                    inWindow++;
                    missing += near(x, y, (px, py) -> colour.is(shown.getRGB(px, py))) ? 0 : 1;
                }
                if (colour.is(shown.getRGB(x, y))) {
                    inShown++;
                    extra += near(x, y, (px, py) -> colour.is(window[py * SIZE + px])) ? 0 : 1;
                }
            }
        }
        assertTrue(inWindow > 200 && inShown > 200, what + ": drawn in both, " + inWindow + " and " + inShown + " pixels");
        assertTrue(missing < inWindow / 20, what + ": " + missing + " of the window's " + inWindow + " pixels not in the SVG");
        assertTrue(extra < inShown / 20, what + ": " + extra + " of the SVG's " + inShown + " pixels not in the window");
    }

    private interface At {
        boolean is(int x, int y);
    }

    private static boolean near(int x, int y, At at) {
        for (int dy = -NEAR; dy <= NEAR; dy++) {
            for (int dx = -NEAR; dx <= NEAR; dx++) {
                int px = x + dx;
                int py = y + dy;
                if (px >= 0 && py >= 0 && px < SIZE && py < SIZE && at.is(px, py)) {
                    return true;
                }
            }
        }
        return false;
    }
}
