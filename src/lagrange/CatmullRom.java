package lagrange;

/**
 * Catmull-Rom curves, the "other scheme" the lecture names beside the four-point scheme and the
 * J-splines: a cubic through each edge P_i P_i+1 of a polyline, made from the four points
 * P_i-1, P_i, P_i+1, P_i+2 around it, with knots t_0 = 0, t_i+1 = t_i + |P_i+1 - P_i|^alpha
 * (alpha 0 uniform, 1/2 centripetal, 1 chordal).
 *
 * <p>Why it belongs in this lecture: it is evaluated by Barry and Goldman's pyramid ("A
 * recursive evaluation algorithm for a class of Catmull-Rom splines", SIGGRAPH 1988), which is
 * Neville's pyramid over the four points, stopped below its top. Level 1 holds the three lines
 * through neighbouring points, L01, L12, L23, each the lecture's P(t, t_a, P_a, t_b, P_b); level 2
 * the two parabolas L012 and L123, blends of those with Neville's own weights
 * (t - t_i-1) / (t_i+1 - t_i-1) and (t - t_i) / (t_i+2 - t_i); Neville's top would blend these with
 * (t - t_i-1) / (t_i+2 - t_i-1) into the cubic through all four points. Catmull-Rom blends them
 * instead with (t - t_i) / (t_i+1 - t_i), over the edge's own interval: each parabola interpolates
 * P_i and P_i+1, so the blend does too, and neighbouring segments share a tangent at P_i. Every blend
 * is {@link Neville}'s, evaluated from its nearer end, so the curve passes exactly through every
 * point.
 *
 * <p>The ends get phantom points P_-1 = 2 P_0 - P_1 and P_m = 2 P_m-1 - P_m-2, so that the first and
 * the last edge are curved as the inner ones. Each segment is evaluated with its knots shifted so
 * that t_i = 0 (the same cubic: the pyramid depends on differences of knots only), which makes a
 * segment depend on its four points alone, to the bit, wherever it lies in the polyline.
 */
public final class CatmullRom {

    /** The longest array a JVM is sure to allocate. */
    private static final long MOST_SAMPLES = Integer.MAX_VALUE - 8;

    private CatmullRom() {
    }

    /**
     * Samples the Catmull-Rom curve through {@code points}: segment i, from P_i to P_i+1, at
     * t = t_i + k (t_i+1 - t_i) / perEdge for k = 0..perEdge-1, then the last point; so m >= 2
     * points give (m - 1) perEdge + 1 samples, with point i exactly at index i * perEdge. One point
     * gives a copy of itself, none none. Points may have any dimension of at least 1.
     *
     * <p>Cost: O(m * perEdge) time and space for points of a fixed dimension: six blends per
     * coordinate a sample.
     *
     * @param points {@code points[i]} holds the coordinates of point i; not modified
     * @param perEdge samples per edge, at least 1
     * @param alpha the knots' exponent, 0 (uniform) to 1 (chordal); 0.5 is centripetal, the one
     *     without cusps or loops within an edge
     * @return new arrays: the samples, in order
     * @throws IllegalArgumentException if perEdge is below 1 or makes more samples than an array
     *     holds, alpha is not within 0..1, points or a point is null, a point has no coordinates
     *     or another dimension than point 0, a coordinate is NaN or infinite, two consecutive
     *     points are equal (the message names the index), or the curve leaves the double range
     */
    public static double[][] sample(double[][] points, int perEdge, double alpha) {
        requireArguments(points, perEdge, alpha);
        int m = points.length;
        if (m < 2) {
            return m == 0 ? new double[0][] : new double[][] {points[0].clone()};
        }
        double[][] curve = new double[(m - 1) * perEdge + 1][];
        for (int i = 0; i + 1 < m; i++) {
            double[] before = i == 0 ? phantom(points[0], points[1]) : points[i - 1];
            double[] after = i + 2 == m ? phantom(points[m - 1], points[m - 2]) : points[i + 2];
            Segment segment = new Segment(before, points[i], points[i + 1], after, alpha);
            for (int k = 0; k < perEdge; k++) {
                curve[i * perEdge + k] = segment.at(segment.length * k / perEdge, i);
            }
            if (i + 2 == m) {
                curve[curve.length - 1] = segment.at(segment.length, i);
            }
        }
        return curve;
    }

    /** The point beyond an end: {@code end} mirrored away from {@code next}, 2 end - next. */
    private static double[] phantom(double[] end, double[] next) {
        double[] mirrored = new double[end.length];
        for (int d = 0; d < end.length; d++) {
            mirrored[d] = 2 * end[d] - next[d];
        }
        return mirrored;
    }

    /**
     * One segment's pyramid: the four points and their knots -d0, 0, d1, d1 + d2, where d is an
     * edge's length to the power alpha.
     */
    static final class Segment {

        private final double[][] p;
        private final double d0;
        /** The knot interval of the segment's own edge, t_i+1 - t_i. */
        final double length;
        private final double d2;

        Segment(double[] p0, double[] p1, double[] p2, double[] p3, double alpha) {
            p = new double[][] {p0, p1, p2, p3};
            d0 = Math.pow(distance(p0, p1), alpha);
            length = Math.pow(distance(p1, p2), alpha);
            d2 = Math.pow(distance(p2, p3), alpha);
        }

        /**
         * The segment's point at t, from 0 (P_i) to {@link #length} (P_i+1); {@code index}, i,
         * names the segment when the curve overflows.
         */
        double[] at(double t, int index) {
            double[] point = new double[p[1].length];
            for (int d = 0; d < point.length; d++) {
                double l01 = Neville.blend(p[0][d], p[1][d], (t + d0) / d0);
                double l12 = Neville.blend(p[1][d], p[2][d], t / length);
                double l23 = Neville.blend(p[2][d], p[3][d], (t - length) / d2);
                double l012 = Neville.blend(l01, l12, (t + d0) / (d0 + length));
                double l123 = Neville.blend(l12, l23, t / (length + d2));
                point[d] = Neville.blend(l012, l123, t / length);
                if (!Double.isFinite(point[d])) {
                    throw new IllegalArgumentException("the Catmull-Rom segment from points[" + index + "] to points["
                            + (index + 1) + "] leaves the double range (its coordinate " + d + " is " + point[d]
                            + "): scale the points down");
                }
            }
            return point;
        }

        private static double distance(double[] a, double[] b) {
            double distance = 0;
            for (int d = 0; d < a.length; d++) {
                distance = Math.hypot(distance, a[d] - b[d]);
            }
            return distance;
        }
    }

    /** Coordinates compared with ==, so that 0.0 and -0.0 are one place, as their distance 0 says. */
    private static boolean samePlace(double[] a, double[] b) {
        for (int d = 0; d < a.length; d++) {
            if (a[d] != b[d]) {
                return false;
            }
        }
        return true;
    }

    private static void requireArguments(double[][] points, int perEdge, double alpha) {
        if (perEdge < 1) {
            throw new IllegalArgumentException("perEdge is " + perEdge + ": each edge needs at least one sample");
        }
        if (!(alpha >= 0 && alpha <= 1)) {
            throw new IllegalArgumentException("alpha is " + alpha
                    + ": it must be between 0 (uniform) and 1 (chordal); 0.5 is centripetal");
        }
        if (points == null) {
            throw new IllegalArgumentException("points is null");
        }
        // (m - 1) perEdge + 1 samples; one point or none make one or none, whatever perEdge
        if ((long) (points.length - 1) * perEdge + 1 > MOST_SAMPLES) {
            throw new IllegalArgumentException(points.length + " points with perEdge = " + perEdge
                    + " make more samples than an array holds");
        }
        for (int i = 0; i < points.length; i++) {
            if (points[i] == null) {
                throw new IllegalArgumentException("points[" + i + "] is null");
            }
            if (points[i].length == 0 || points[i].length != points[0].length) {
                throw new IllegalArgumentException("points[" + i + "] has " + points[i].length
                        + " coordinates: every point needs the dimension of points[0] (" + points[0].length + "), at least 1");
            }
            Validation.requireFinite(points[i], "points[" + i + "]");
            if (i > 0 && samePlace(points[i - 1], points[i])) {
                throw new IllegalArgumentException("points[" + (i - 1) + "] and points[" + i + "] are equal ("
                        + java.util.Arrays.toString(points[i]) + "): an edge of length 0 has no knot interval");
            }
        }
    }
}
