package lagrange;

/**
 * Interpolating subdivision of a polyline, as in the lecture's Project 1 part B: each round
 * inserts one new point in every edge (P_i, P_i+1) and keeps the old points, so the polyline
 * converges to a smooth curve through the original points.
 *
 * <p>The new point of an edge is the Lagrange polynomial (evaluated by {@link Neville}) through
 * the edge's neighbours P_i-1, P_i, P_i+1, P_i+2, one polynomial per coordinate, at the middle
 * of the edge's parameter interval. The parameters come from edge lengths: the first neighbour
 * has t = 0 and each next one adds the Euclidean length of the edge before it. The first and the
 * last edge use the three neighbours P_0, P_1, P_2 and P_m-3, P_m-2, P_m-1; two points use both.
 * With equal edge lengths this is the four-point scheme: the new point is
 * (-P_i-1 + 9 P_i + 9 P_i+1 - P_i+2) / 16 inside and (3 P_0 + 6 P_1 - P_2) / 8 at the ends.
 *
 * <p>Cost: O(m * 2^levels) for m points of a fixed dimension. Bad input (levels out of range,
 * null, mixed or zero dimensions, NaN or infinite coordinates) gets an
 * {@link IllegalArgumentException} naming the problem; inputs are never modified.
 */
public final class Subdivision {

    /** The most rounds {@link #refine} performs; 30 points become 7,425 at this level. */
    public static final int MAX_LEVELS = 8;

    /**
     * An edge shorter than this fraction of its neighbours' parameter span counts as a repeated
     * point: a neighbour behind it would be a near-double node with weights near 1/fraction,
     * amplifying round-off without bound, so it is left out; such an edge itself gets its plain
     * midpoint. No edge a user draws is this short; it keeps the output finite in any case.
     */
    private static final double NEGLIGIBLE_EDGE = 0x1p-40;

    /** The weights of the plain midpoint of an edge. */
    private static final double[] MIDPOINT_WEIGHTS = {0.5, 0.5};

    private Subdivision() {
    }

    /**
     * Refines the polyline {@code points} by {@code levels} rounds of the scheme in the class
     * comment. Consecutive equal points (a double click) are first merged into one, so that no
     * edge has length 0; then m points become (m-1) * 2^levels + 1, with original point i
     * unchanged at index i * 2^levels. No points give none, one point gives a copy of it. Inputs
     * are not modified. The output holds no NaN or infinity: merging, and leaving out a neighbour
     * behind a negligibly short edge, keep the weights bounded, and lengths and parameters are
     * scaled by powers of two, so coordinates near 1e100 or 1e-100 work as well as pixels.
     *
     * <p>Cost: O(m * 2^levels) time and space for points of a fixed dimension.
     *
     * @param points {@code points[i]} holds the coordinates of point i, any dimension of at least 1
     * @param levels the number of rounds, 0 to {@link #MAX_LEVELS}
     * @return new arrays: the refined points, in order
     * @throws IllegalArgumentException if levels is below 0 or above MAX_LEVELS, points or a
     *     point is null, a point has no coordinates or another dimension than point 0, or a
     *     coordinate is NaN or infinite (the message names the point and the coordinate)
     */
    public static double[][] refine(double[][] points, int levels) {
        if (levels < 0 || levels > MAX_LEVELS) {
            throw new IllegalArgumentException("levels is " + levels
                    + ": it must be between 0 and MAX_LEVELS (" + MAX_LEVELS + ")");
        }
        double[][] corners = copyMergingRepeats(points);
        if (corners.length < 2) {
            return corners;
        }
        // Every point is computed once, in place: round r fills the odd multiples of spacing / 2^r.
        int spacing = 1 << levels;
        double[][] curve = new double[(corners.length - 1) * spacing + 1][];
        for (int i = 0; i < corners.length; i++) {
            curve[i * spacing] = corners[i];
        }
        double[] edgeLengths = new double[curve.length];
        // Neville takes exactly its nodes, so one reusable parameter array per stencil size.
        double[][] parameters = {null, null, new double[2], new double[3], new double[4]};
        for (int step = spacing; step > 1; step /= 2) {
            insertMidpoints(curve, step, edgeLengths, parameters);
        }
        return curve;
    }

    /** One round on the points at the multiples of step, writing the points halfway between. */
    private static void insertMidpoints(double[][] curve, int step, double[] edgeLengths,
            double[][] parameters) {
        int edges = (curve.length - 1) / step;
        for (int e = 0; e < edges; e++) {
            edgeLengths[e] = distance(curve[e * step], curve[(e + 1) * step]);
        }
        for (int e = 0; e < edges; e++) {
            // The neighbours are points first..last of this round: e-1..e+2, clipped at the ends.
            int first = Math.max(0, e - 1);
            int last = Math.min(edges, e + 2);
            double span = 0;
            for (int k = first; k < last; k++) {
                span += edgeLengths[k];
            }
            double negligible = NEGLIGIBLE_EDGE * span;
            int newIndex = e * step + step / 2;
            if (edgeLengths[e] <= negligible) {
                curve[newIndex] = combine(MIDPOINT_WEIGHTS, curve, e, step);
                continue;
            }
            if (first < e && edgeLengths[first] <= negligible) {
                first++;
            }
            if (last > e + 1 && edgeLengths[last - 1] <= negligible) {
                last--;
            }
            double[] ts = parameters[last - first + 1]; // ts[0] stays 0, the first neighbour's
            for (int k = 1; k < ts.length; k++) {
                ts[k] = ts[k - 1] + edgeLengths[first + k - 1];
            }
            // Scaling all parameters by one power of two is exact and leaves the weights as they
            // are, but keeps their products of differences clear of overflow and underflow.
            double unit = Math.scalb(1.0, -Math.getExponent(ts[ts.length - 1]));
            for (int k = 1; k < ts.length; k++) {
                ts[k] *= unit;
            }
            double middle = (ts[e - first] + ts[e - first + 1]) / 2;
            curve[newIndex] = combine(Neville.weights(ts, middle), curve, first, step);
        }
    }

    /** The point sum of weights[k] times the point at (first + k) * step. */
    private static double[] combine(double[] weights, double[][] curve, int first, int step) {
        double[] point = new double[curve[0].length];
        for (int k = 0; k < weights.length; k++) {
            double[] neighbour = curve[(first + k) * step];
            for (int d = 0; d < point.length; d++) {
                point[d] += weights[k] * neighbour[d];
            }
        }
        return point;
    }

    /**
     * The Euclidean distance, computed on the differences scaled by a power of two (exactly) so
     * that their squares neither overflow for huge coordinates nor underflow for tiny ones.
     */
    private static double distance(double[] a, double[] b) {
        double largest = 0;
        for (int d = 0; d < a.length; d++) {
            largest = Math.max(largest, Math.abs(b[d] - a[d]));
        }
        if (largest == 0) {
            return 0;
        }
        double unit = Math.scalb(1.0, Math.getExponent(largest));
        double squares = 0;
        for (int d = 0; d < a.length; d++) {
            double scaled = (b[d] - a[d]) / unit;
            squares += scaled * scaled;
        }
        return Math.sqrt(squares) * unit;
    }

    /** Coordinates compared with ==, so that 0.0 and -0.0 are one place. */
    private static boolean samePlace(double[] a, double[] b) {
        for (int d = 0; d < a.length; d++) {
            if (a[d] != b[d]) {
                return false;
            }
        }
        return true;
    }

    /** Checks the points and copies them, leaving out each point equal to the one before it. */
    private static double[][] copyMergingRepeats(double[][] points) {
        if (points == null) {
            throw new IllegalArgumentException("points is null");
        }
        double[][] kept = new double[points.length][];
        int count = 0;
        for (int i = 0; i < points.length; i++) {
            double[] point = points[i];
            if (point == null) {
                throw new IllegalArgumentException("point " + i + " is null");
            }
            if (point.length == 0) {
                throw new IllegalArgumentException(
                        "point " + i + " has no coordinates: the dimension must be at least 1");
            }
            if (point.length != points[0].length) {
                throw new IllegalArgumentException("point " + i + " has " + point.length
                        + " coordinates but point 0 has " + points[0].length
                        + ": all points need the same dimension");
            }
            for (int d = 0; d < point.length; d++) {
                Validation.requireFinite(point[d], "point " + i + ", coordinate " + d);
            }
            if (count == 0 || !samePlace(kept[count - 1], point)) {
                kept[count++] = point.clone();
            }
        }
        return java.util.Arrays.copyOf(kept, count);
    }
}
