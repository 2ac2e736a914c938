package lagrange.curve;

/**
 * Fewer vertices for the same picture: a refined curve has far more points than a drawing needs
 * where it is nearly straight, and a renderer's cost grows with the vertices it strokes.
 */
public final class Polyline {

    /**
     * The smallest tolerance: distances are compared squared, and its square, 2^-1000, is still
     * a normal double, so that no distance beyond it underflows to within it.
     */
    public static final double MIN_TOLERANCE = 0x1p-500;

    private Polyline() {
    }

    /**
     * Writes into {@code kept}, in order, the indices of the points of {@code points} (each at
     * least 2-D; x and y are its first two coordinates) that a drawing needs: the first and the last, every
     * {@code keepEvery}-th (the points a user placed), and wherever the vertices left out would
     * stray more than {@code tolerance} from the chord that replaces them. A chord replaces at most
     * {@code maxRun} steps, which bounds the cost to O(m maxRun) for m points. Returns how many
     * indices were written.
     *
     * @throws IllegalArgumentException if {@code kept} is shorter than {@code points},
     *     keepEvery or maxRun is not positive, or tolerance is below {@link #MIN_TOLERANCE} or NaN
     */
    public static int simplify(double[][] points, int keepEvery, double tolerance, int maxRun, int[] kept) {
        if (kept.length < points.length) {
            throw new IllegalArgumentException("room for " + kept.length + " indices, not for " + points.length);
        }
        if (keepEvery < 1 || !(tolerance >= MIN_TOLERANCE) || maxRun < 1) {
            throw new IllegalArgumentException("keepEvery " + keepEvery + " and maxRun " + maxRun
                    + " must be positive, tolerance " + tolerance + " at least " + MIN_TOLERANCE);
        }
        if (points.length == 0) {
            return 0;
        }
        kept[0] = 0;
        int count = 1;
        int anchor = 0;
        for (int k = 1; k < points.length; k++) {
            // with nothing between anchor and k neither holds: maxRun >= 1 and no point strays
            if (k - anchor > maxRun || strays(points, anchor, k, tolerance)) {
                kept[count++] = k - 1;
                anchor = k - 1;
            }
            if (k % keepEvery == 0 || k == points.length - 1) {
                kept[count++] = k;
                anchor = k;
            }
        }
        return count;
    }

    /**
     * Whether a point strictly between a and b lies farther than tolerance from the chord a-b.
     * Distances are compared squared, without Math.hypot: a drag simplifies every curve again,
     * thousands of points a frame. A square that overflows (a coordinate beyond about 1e150, far
     * off any window) counts as farther, so that vertex is kept.
     */
    private static boolean strays(double[][] points, int a, int b, double tolerance) {
        double ax = points[a][0];
        double ay = points[a][1];
        double dx = points[b][0] - ax;
        double dy = points[b][1] - ay;
        double lengthSquared = dx * dx + dy * dy;
        double toleranceSquared = tolerance * tolerance;
        for (int j = a + 1; j < b; j++) {
            double px = points[j][0] - ax;
            double py = points[j][1] - ay;
            // the distance to the segment: to the line between its ends, to the nearer end beyond them
            double along = px * dx + py * dy; // times the length
            double cross = px * dy - py * dx;
            double squared = along <= 0 ? px * px + py * py
                    : along >= lengthSquared ? (px - dx) * (px - dx) + (py - dy) * (py - dy)
                    : cross * cross / lengthSquared;
            if (!(squared <= toleranceSquared)) { // NaN from an overflow: farther
                return true;
            }
        }
        return false;
    }
}
