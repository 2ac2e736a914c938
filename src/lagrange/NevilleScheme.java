package lagrange;

import lagrange.Subdivision.Parametrization;

/**
 * The rounds of {@link Subdivision#refine}: the new point of an edge is the Lagrange polynomial
 * through the edge's four neighbours (three at the end edges), at the middle of the edge's
 * parameter interval, with parameter steps from the {@link Parametrization}. One object per call
 * holds the scratch arrays, so that a round allocates nothing but its new points.
 */
final class NevilleScheme implements Refinement.Round {

    /**
     * A parameter step of at most this fraction of its neighbours' span counts as a repeated
     * point: a neighbour behind it would be a near-double node with weights near 1/fraction,
     * amplifying round-off without bound, so it is left out; such an edge itself gets its plain
     * midpoint. No edge a user draws is this short; it keeps the output finite in any case.
     */
    private static final double NEGLIGIBLE_EDGE = 0x1p-40;

    /** The weights of the plain midpoint of an edge. */
    private static final double[] MIDPOINT_WEIGHTS = {1.0 / 2, 1.0 / 2};

    private final Parametrization parametrization;

    /** The parameter step of each edge of the current round. */
    private final double[] steps;

    /** Parameters and weights of the 2, 3 or 4 neighbours, one reusable array per count. */
    private final double[][] parameters = {null, null, new double[2], new double[3], new double[4]};
    private final double[][] weights = {null, null, new double[2], new double[3], new double[4]};

    NevilleScheme(Parametrization parametrization, int curveLength) {
        this.parametrization = parametrization;
        this.steps = new double[(curveLength - 1) / 2];
    }

    @Override
    public void insertMidpoints(double[][] curve, int step) {
        int edges = (curve.length - 1) / step;
        for (int e = 0; e < edges; e++) {
            steps[e] = step(parametrization, curve[e * step], curve[(e + 1) * step]);
        }
        for (int e = 0; e < edges; e++) {
            // The neighbours are points first..last of this round: e-1..e+2, clipped at the ends.
            int first = Math.max(0, e - 1);
            int last = Math.min(edges, e + 2);
            double span = 0;
            for (int k = first; k < last; k++) {
                span += steps[k];
            }
            double negligible = NEGLIGIBLE_EDGE * span;
            int newIndex = e * step + step / 2;
            if (steps[e] <= negligible) {
                curve[newIndex] = combine(MIDPOINT_WEIGHTS, curve, e, step);
                continue;
            }
            // edge e is not negligible, so these drop only a neighbour beyond it
            if (steps[first] <= negligible) {
                first++;
            }
            if (steps[last - 1] <= negligible) {
                last--;
            }
            double[] ts = parameters[last - first + 1]; // ts[0] stays 0, the first neighbour's
            for (int k = 1; k < ts.length; k++) {
                ts[k] = ts[k - 1] + steps[first + k - 1];
            }
            // Scaling all parameters by one power of two is exact and leaves the weights as they
            // are, but keeps their products of differences clear of overflow and underflow.
            double unit = Math.scalb(1.0, -Math.getExponent(ts[ts.length - 1]));
            for (int k = 1; k < ts.length; k++) {
                ts[k] *= unit;
            }
            double middle = (ts[e - first] + ts[e - first + 1]) / 2;
            double[] w = weights[ts.length];
            lagrangeWeights(ts, middle, w);
            curve[newIndex] = combine(w, curve, first, step);
        }
    }

    /** The parameter step of the edge from a to b: 1, its length, or the square root of its length. */
    static double step(Parametrization parametrization, double[] a, double[] b) {
        switch (parametrization) {
            case UNIFORM:
                return 1;
            case CENTRIPETAL:
                return Math.sqrt(distance(a, b));
            default:
                return distance(a, b);
        }
    }

    /**
     * The Lagrange weights at t, w[i] = prod over k != i of (t - ts[k]) / (ts[i] - ts[k]), with
     * the very operations of {@link Neville#weights} (a test checks they agree to the bit), but
     * into a reused array: a drag at level 8 needs 7,425 of them per frame.
     */
    private static void lagrangeWeights(double[] ts, double t, double[] w) {
        for (int i = 0; i < ts.length; i++) {
            double numerator = 1;
            double denominator = 1;
            for (int k = 0; k < ts.length; k++) {
                if (k != i) {
                    numerator *= t - ts[k];
                    denominator *= ts[i] - ts[k];
                }
            }
            w[i] = numerator / denominator;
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
     * that their squares neither overflow for huge coordinates nor underflow for tiny ones. Equal
     * points need no case of their own: 0 over the (subnormal) unit 2^-1023 is still 0.
     */
    private static double distance(double[] a, double[] b) {
        double largest = 0;
        for (int d = 0; d < a.length; d++) {
            largest = Math.max(largest, Math.abs(b[d] - a[d]));
        }
        double unit = Math.scalb(1.0, Math.getExponent(largest));
        double squares = 0;
        for (int d = 0; d < a.length; d++) {
            double scaled = (b[d] - a[d]) / unit;
            squares += scaled * scaled;
        }
        return Math.sqrt(squares) * unit;
    }
}
