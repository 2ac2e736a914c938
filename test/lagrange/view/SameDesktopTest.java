package lagrange.view;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.File;
import java.io.IOException;
import java.util.ArrayList;
import java.util.List;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;

/**
 * "The desktop does not change": every example, the pyramid with each explanation, three curves
 * and every lesson page, at 600 x 600 and 1920 x 1080, drawn through the project's canvas, give
 * the pictures the desktop drew before the views moved onto it (test/data/desktop-before, made
 * by {@link DesktopPictures} at that commit, with its faces named as every surface now names
 * them, DejaVu Sans and DejaVu Sans Mono, where it asked for Java's logical SansSerif and
 * Monospaced, which fontconfig maps to whatever is installed: here Monospaced had become Noto Sans
 * Mono): a mean difference of at most one grey level, and no 30 x 30 region whose mean differs
 * by more. Drawn through the canvas they are the same pixels.
 */
class SameDesktopTest {

    private static final double MOST_MEAN = 1;
    private static final int REGION = 30;

    @Test
    void everyFrameIsThePictureTheDesktopDrewBefore() {
        List<String> compared = new ArrayList<>();
        List<String> different = new ArrayList<>();
        DesktopPictures.frames((name, g) -> {
            g.loadPixels();
            BufferedImage before = read(new File(DesktopPictures.BEFORE, name + ".png"));
            assertEquals(before.getWidth() * before.getHeight(), g.pixels.length, name);
            double[] worst = difference(before, g.pixels, g.width);
            if (worst[0] > MOST_MEAN || worst[1] > MOST_MEAN) {
                different.add(name + String.format(java.util.Locale.ROOT, ": mean %.3f, worst region %.3f", worst[0], worst[1]));
            }
            compared.add(name);
        });
        assertEquals(DesktopPictures.BEFORE.list((d, n) -> n.endsWith(".png")).length, compared.size(), "every picture drawn again");
        assertTrue(different.isEmpty(), String.join("\n", different));
    }

    /** The mean difference per channel over the picture, and the largest over its regions. */
    static double[] difference(BufferedImage before, int[] after, int width) {
        int height = before.getHeight();
        long total = 0;
        double worstRegion = 0;
        for (int top = 0; top < height; top += REGION) {
            for (int left = 0; left < width; left += REGION) {
                long region = 0;
                int count = 0;
                for (int y = top; y < Math.min(height, top + REGION); y++) {
                    for (int x = left; x < Math.min(width, left + REGION); x++) {
                        int a = before.getRGB(x, y);
                        int b = after[y * width + x];
                        int d = Math.abs((a >> 16 & 0xFF) - (b >> 16 & 0xFF)) + Math.abs((a >> 8 & 0xFF) - (b >> 8 & 0xFF))
                                + Math.abs((a & 0xFF) - (b & 0xFF));
                        region += d;
                        count += 3;
                    }
                }
                total += region;
                worstRegion = Math.max(worstRegion, (double) region / count);
            }
        }
        return new double[] {(double) total / (3.0 * width * height), worstRegion};
    }

    private static BufferedImage read(File picture) {
        try {
            return ImageIO.read(picture);
        } catch (IOException unreadable) {
            throw new AssertionError(picture + " cannot be read", unreadable);
        }
    }
}
