package lagrange;

import lagrange.Subdivision.Parametrization;

/**
 * The t-values of a polyline's points, as the lecture's curve uses them ("use edge-lengths to
 * compute the t-values"): t_0 = 0, and each edge adds its parameter step, 1 (uniform), its
 * length (chordal) or the square root of its length (centripetal). {@link Subdivision#refine}
 * takes the same steps for its first round, so t_i - t_j is the span between two of its
 * neighbours; a point equal to the one before it is one place, and adds nothing. O(m) for m
 * points of a fixed dimension.
 */
public final class TValues {

    private TValues() {
    }

    /**
     * The t-value of each of {@code points}, from 0, ascending.
     *
     * @throws IllegalArgumentException if the parametrization, the points or a point is null, a
     *     point has no coordinates or another dimension than point 0, a coordinate is NaN or
     *     infinite, or the t-values pass {@link Double#MAX_VALUE} (the message says where)
     */
    public static double[] of(double[][] points, Parametrization parametrization) {
        if (parametrization == null) {
            throw new IllegalArgumentException("parametrization is null");
        }
        Refinement.requirePoints(points);
        double[] t = new double[points.length];
        for (int i = 1; i < points.length; i++) {
            boolean repeat = Refinement.samePlace(points[i - 1], points[i]);
            t[i] = t[i - 1] + (repeat ? 0 : NevilleScheme.step(parametrization, points[i - 1], points[i]));
            if (!Double.isFinite(t[i])) {
                throw new IllegalArgumentException("the " + parametrization + " t-value of point " + i
                        + " is beyond " + Double.MAX_VALUE + ": scale the points down");
            }
        }
        return t;
    }
}
