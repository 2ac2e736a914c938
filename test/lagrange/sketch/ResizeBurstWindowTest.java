package lagrange.sketch;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import lagrange.window.Layout;
import org.junit.jupiter.api.Test;
import processing.data.JSONObject;

/**
 * The window survives a burst of resizes (issue 27, item 1). Without {@link ResizeSafeJava2D}
 * a burst like this one ends Processing's animation thread ({@code IllegalStateException:
 * Buffers have not been created} in {@code PSurfaceAWT.render}): no snapshot comes, the window
 * keeps its stale frame, and ESC does not quit. Measured: with the stock renderer, 60 sizes 30 ms
 * apart ended the thread in every run in which the window was found (2 of 2, and 3 of 3 at
 * 200 sizes 10 ms apart); with it, none of 11.
 */
class ResizeBurstWindowTest {

    /** The size the burst ends on: squarer than 1.3, so the layout has its band below the stage. */
    private static final int WIDTH = 900;
    private static final int HEIGHT = 700;

    @Test
    void afterABurstOfResizesTheSketchStillDrawsAtTheNewSizeAndQuitsWithEsc() throws Exception {
        try (RealWindow window = new RealWindow()) {
            window.resizeBurst(sizes(60), 30, 40, 50);
            window.resizeBurst(List.of(new int[] {WIDTH, HEIGHT}), 1000);
            window.key("p");
            BufferedImage picture = RealWindow.image(window.awaitPicture("P000.jpg"));
            JSONObject data = RealWindow.json(window.awaitPicture("P000.json"));
            assertEquals(WIDTH, picture.getWidth(), "the snapshot has the window's new width");
            assertEquals(HEIGHT, picture.getHeight(), "the snapshot has the window's new height");
            assertEquals(Layout.of(WIDTH, HEIGHT, 0).scale(), data.getJSONObject("view").getDouble("scale"), 1e-12,
                    "the stage is laid out for the new size, not stretched from an old one");
            assertFalse(window.log().contains("Exception"), "the sketch printed: " + window.log());

            BufferedImage screen = window.screen();
            assertEquals(WIDTH, screen.getWidth());
            assertEquals(HEIGHT, screen.getHeight());
            // the snapshot's notice shows on screen only, at the bottom: compare what lies above it
            double differing = differingFraction(picture, screen, HEIGHT * 3 / 5);
            assertTrue(differing < 0.01, "the window shows the frame drawn at its size, not a stretched"
                    + " older one: " + differing + " of the pixels differ from the snapshot");

            window.key("Escape");
            assertTrue(window.endsWithin(10_000), "ESC quits: " + window.log());
        }
    }

    /** Sizes from 400 x 300 to 1100 x 900, the same every run. */
    private static List<int[]> sizes(int count) {
        Random random = new Random(27);
        List<int[]> sizes = new ArrayList<>();
        for (int k = 0; k < count; k++) {
            sizes.add(new int[] {400 + random.nextInt(701), 300 + random.nextInt(601)});
        }
        return sizes;
    }

    /** The fraction of pixels in the top {@code rows} rows whose colour differs by more than JPEG's noise. */
    private static double differingFraction(BufferedImage a, BufferedImage b, int rows) {
        final int jpegNoise = 48;
        int differing = 0;
        for (int y = 0; y < rows; y++) {
            for (int x = 0; x < a.getWidth(); x++) {
                int p = a.getRGB(x, y);
                int q = b.getRGB(x, y);
                for (int shift = 0; shift <= 16; shift += 8) {
                    if (Math.abs((p >> shift & 0xff) - (q >> shift & 0xff)) > jpegNoise) {
                        differing++;
                        break;
                    }
                }
            }
        }
        return differing / (double) (rows * a.getWidth());
    }
}
