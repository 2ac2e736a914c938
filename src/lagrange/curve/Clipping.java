package lagrange.curve;

/**
 * The part of a segment inside a rectangle (Liang and Barsky's parametric clipping): the global
 * polynomial swings to coordinates far beyond the window, which a renderer handles badly or
 * slowly, so only what can be seen is drawn.
 */
public final class Clipping {

    private static final int SIDES = 4;

    private Clipping() {
    }

    /**
     * Clips the segment (x0, y0)-(x1, y1) to the rectangle left..right x top..bottom. Writes the
     * visible part into {@code out} as {x0, y0, x1, y1} and returns true, or returns false when
     * no part is inside. An end inside the rectangle is written unchanged. O(1).
     */
    public static boolean segment(double x0, double y0, double x1, double y1,
            double left, double top, double right, double bottom, double[] out) {
        double dx = x1 - x0;
        double dy = y1 - y0;
        // the segment is (x0, y0) + u (dx, dy) for u in [enter, leave]; each side, p u <= q,
        // narrows the range: with p < 0 the segment enters at u = q / p, with p > 0 it leaves
        // there, with p = 0 it runs parallel to the side, inside it when q >= 0
        double enter = 0;
        double leave = 1;
        for (int side = 0; side < SIDES; side++) {
            double p = switch (side) {
                case 0 -> -dx;
                case 1 -> dx;
                case 2 -> -dy;
                default -> dy;
            };
            double q = switch (side) {
                case 0 -> x0 - left;
                case 1 -> right - x0;
                case 2 -> y0 - top;
                default -> bottom - y0;
            };
            if (p == 0) {
                if (q < 0) {
                    return false;
                }
            } else if (p < 0) {
                enter = Math.max(enter, q / p);
            } else {
                leave = Math.min(leave, q / p);
            }
        }
        if (enter > leave) {
            return false;
        }
        out[0] = enter == 0 ? x0 : x0 + enter * dx;
        out[1] = enter == 0 ? y0 : y0 + enter * dy;
        out[2] = leave == 1 ? x1 : x0 + leave * dx;
        out[3] = leave == 1 ? y1 : y0 + leave * dy;
        return true;
    }
}
