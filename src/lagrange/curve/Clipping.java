package lagrange.curve;

/**
 * The part of a segment inside a rectangle (Liang and Barsky's parametric clipping): the global
 * polynomial swings to coordinates far beyond the window, which a renderer handles badly or
 * slowly, so only what can be seen is drawn.
 */
public final class Clipping {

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
        // the segment is (x0, y0) + u (dx, dy) for u in [enter, leave]: the range inside both slabs
        double enter = Math.max(0, Math.max(entry(x0, dx, left, right), entry(y0, dy, top, bottom)));
        double leave = Math.min(1, Math.min(exit(x0, dx, left, right), exit(y0, dy, top, bottom)));
        if (enter > leave) {
            return false;
        }
        // u = 0 gives x0 exactly; u = 1 would give x0 + (x1 - x0), which rounding may move off x1
        out[0] = x0 + enter * dx;
        out[1] = y0 + enter * dy;
        out[2] = leave == 1 ? x1 : x0 + leave * dx;
        out[3] = leave == 1 ? y1 : y0 + leave * dy;
        return true;
    }

    /**
     * Where p0 + u d enters the slab low..high; with d = 0 it enters no later than u = 0 (whether
     * it is inside at all, {@link #exit} tells).
     */
    private static double entry(double p0, double d, double low, double high) {
        if (d == 0) {
            return 0;
        }
        return Math.min((low - p0) / d, (high - p0) / d);
    }

    /** Where p0 + u d leaves the slab low..high; with d = 0, +infinity inside it, -infinity outside. */
    private static double exit(double p0, double d, double low, double high) {
        if (d == 0) {
            return within(p0, low, high) ? Double.POSITIVE_INFINITY : Double.NEGATIVE_INFINITY;
        }
        return Math.max((low - p0) / d, (high - p0) / d);
    }

    private static boolean within(double p, double low, double high) {
        return p >= low && p <= high;
    }
}
