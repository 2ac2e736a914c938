package lagrange;

/**
 * Subdivision of an open polyline into a smooth curve, as in the lecture's Project 1 part B:
 * each round inserts one new point in every edge, so m points become (m-1) * 2^levels + 1.
 *
 * <p>{@link #refine} is the lecture's interpolating scheme: the old points stay and the new point
 * of an edge (P_i, P_i+1) is the Lagrange polynomial (the one Neville's algorithm evaluates)
 * through the neighbours P_i-1, P_i, P_i+1, P_i+2, one polynomial per coordinate, at the middle
 * of the edge's parameter interval; the first and the last edge use three neighbours, two points
 * both. The parameters grow by a step per edge chosen by the {@link Parametrization}. With equal
 * steps this is the four-point scheme: (-P_i-1 + 9 P_i + 9 P_i+1 - P_i+2) / 16 inside,
 * (3 P_0 + 6 P_1 - P_2) / 8 at the ends. {@link #jSpline} is Rossignac and Schaefer's J_s family,
 * from that four-point scheme (s = 0) through the cubic B-spline (s = 1) and beyond.
 *
 * <p>Cost: O(m * 2^levels) for m points of a fixed dimension. Bad input (levels out of range,
 * null, mixed or zero dimensions, NaN or infinite coordinates) gets an
 * {@link IllegalArgumentException} naming the problem; inputs are never modified. Finite input
 * never gives NaN or infinity: the answer is the correct finite curve, or an
 * IllegalArgumentException saying that this curve overflows the double range.
 */
public final class Subdivision {

    /** How the parameter t grows along an edge of the polyline, for {@link #refine}. */
    public enum Parametrization {
        /** Steps of 1, whatever the edge length: the plain four-point scheme. */
        UNIFORM,
        /** Steps of the edge's Euclidean length, the lecture's choice. */
        CHORDAL,
        /**
         * Steps of the square root of the edge length (Yuksel, Schaefer and Keyser, "Parameterization
         * and applications of Catmull-Rom curves", CAD 2011): no cusps or loops within an edge.
         */
        CENTRIPETAL
    }

    /** The most rounds {@link #refine} performs; 30 points become 7,425 at this level. */
    public static final int MAX_LEVELS = 8;

    private Subdivision() {
    }

    /**
     * {@code refine(points, levels, Parametrization.CHORDAL)}: the lecture's scheme with the edge
     * lengths as parameter steps. Cost O(m * 2^levels).
     *
     * @throws IllegalArgumentException as {@link #refine(double[][], int, Parametrization)}
     */
    public static double[][] refine(double[][] points, int levels) {
        return refine(points, levels, Parametrization.CHORDAL);
    }

    /**
     * Refines the polyline {@code points} by {@code levels} rounds of the lecture's scheme (see
     * the class comment) with the parameter steps of {@code parametrization}. Consecutive equal
     * points (a double click) are first merged into one; then m points become
     * (m-1) * 2^levels + 1, with point i unchanged at index i * 2^levels. No points give none,
     * one point gives a copy of it. Where an edge is shorter than 2^-40 of its neighbours' span,
     * the neighbour behind it is left out (it would be a near-double node with weights without
     * bound) and the edge itself gets its midpoint; lengths and parameters are scaled by powers
     * of two, so coordinates near 1e300 or 1e-300 work as well as pixels.
     *
     * <p>Cost: O(m * 2^levels) time and space for points of a fixed dimension.
     *
     * @param points {@code points[i]} holds the coordinates of point i, any dimension of at least 1
     * @param levels the number of rounds, 0 to {@link #MAX_LEVELS}
     * @param parametrization the parameter step of an edge: 1, its length or its square root
     * @return new arrays: the refined points, in order
     * @throws IllegalArgumentException if levels is below 0 or above MAX_LEVELS, parametrization,
     *     points or a point is null, a point has no coordinates or another dimension than point
     *     0, a coordinate is NaN or infinite (the message names the point and the coordinate), or
     *     the curve through the points has a coordinate beyond ±{@link Double#MAX_VALUE}
     */
    public static double[][] refine(double[][] points, int levels,
            Parametrization parametrization) {
        requireLevels(levels);
        if (parametrization == null) {
            throw new IllegalArgumentException("parametrization is null");
        }
        return Refinement.run(points, levels,
                curve -> new NevilleScheme(parametrization, curve.length), true,
                "refine (" + parametrization + ")", "scale the points down");
    }

    /**
     * Refines the open polyline {@code points} by {@code levels} rounds of Rossignac and
     * Schaefer's J_s split-and-tweak scheme ("J-splines", CAD 2008). Each round computes, for each
     * inner vertex, D_j = (V_j-1 + V_j+1) / 8 - V_j / 4, and D_0 = D_1, D_last = D_last-1 at the
     * ends; every edge gets M = (V_j + V_j+1) / 2 - (1 - s) (D_j + D_j+1) / 2, and each inner vertex
     * moves to V_j + s D_j while the two end vertices stay. Inside, a vertex becomes
     * (s V_j-1 + (8 - 2s) V_j + s V_j+1) / 8 and an edge point
     * (-(1-s) V_j-1 + (9-s) V_j + (9-s) V_j+1 - (1-s) V_j+2) / 16; the first edge gets
     * ((3+s) V_0 + (6-2s) V_1 - (1-s) V_2) / 8, the last one its mirror image. So J_0 is
     * {@code refine(points, levels, UNIFORM)} (the same points up to round-off, end edges
     * included), J_1 the cubic B-spline, J_1.5 the quintic B-spline, J_0.5 Rossignac's
     * compromise. Two points give their segment, one a copy of it, none none; consecutive equal
     * points are merged first; (m-1) * 2^levels + 1 points out, the first and the last exactly
     * the input's.
     *
     * <p>Cost: O(m * 2^levels) time and space for points of a fixed dimension.
     *
     * @param points {@code points[i]} holds the coordinates of point i, any dimension of at least 1
     * @param levels the number of rounds, 0 to {@link #MAX_LEVELS}
     * @param s the tension: 0 interpolates, 1 and more smooth
     * @return new arrays: the refined points, in order
     * @throws IllegalArgumentException if levels is below 0 or above MAX_LEVELS, s is NaN or
     *     infinite, points or a point is null, a point has no coordinates or another dimension
     *     than point 0, a coordinate is NaN or infinite, or the refined curve has a coordinate
     *     beyond ±{@link Double#MAX_VALUE} (a large |s| makes the scheme grow without bound)
     */
    public static double[][] jSpline(double[][] points, int levels, double s) {
        requireLevels(levels);
        Validation.requireFinite(s, "s");
        return Refinement.run(points, levels,
                curve -> new JSpline(s, curve.length, curve[0].length), false,
                "jSpline with s = " + s, "scale the points down or take a smaller |s|");
    }

    private static void requireLevels(int levels) {
        if (levels < 0 || levels > MAX_LEVELS) {
            throw new IllegalArgumentException("levels is " + levels
                    + ": it must be between 0 and MAX_LEVELS (" + MAX_LEVELS + ")");
        }
    }
}
