package lagrange.sketch;

import lagrange.view.Offscreen;
import java.util.function.IntBinaryOperator;

/** Colour checks on ARGB pixels, with room for anti-aliasing and JPEG's loss. */
public final class Pixels {

    /** JPEG at Processing's quality and anti-aliased edges move a channel by up to this much. */
    public static final int TOLERANCE = 60;
    /** Offscreen renders lose nothing: only a line's anti-aliased edge strays, by this much. */
    public static final int LOSSLESS_TOLERANCE = 16;

    private Pixels() {
    }

    public static boolean close(int argb, int expected, int tolerance) {
        for (int shift = 0; shift <= 16; shift += 8) {
            if (Math.abs((argb >> shift & 0xFF) - (expected >> shift & 0xFF)) > tolerance) {
                return false;
            }
        }
        return true;
    }

    /** Whether some pixel within {@code radius} of (x, y) has the expected colour, to {@code tolerance}. */
    public static boolean near(IntBinaryOperator pixelAt, int width, int height, int x, int y, int radius, int expected,
            int tolerance) {
        for (int dy = -radius; dy <= radius; dy++) {
            for (int dx = -radius; dx <= radius; dx++) {
                int px = x + dx;
                int py = y + dy;
                if (px >= 0 && py >= 0 && px < width && py < height
                        && close(pixelAt.applyAsInt(px, py), expected, tolerance)) {
                    return true;
                }
            }
        }
        return false;
    }
}
