package lagrange.samples;

import lagrange.Neville;
import lagrange.Neville.Method;

/**
 * The interpolating polynomial of one function's samples, at every plotted column: the nodes,
 * the data (f at each node plus its offset), P by Neville's algorithm, the error |P - f| at each
 * column and its largest value, and the Lebesgue constant of the nodes, the largest over the
 * columns of sum |w_i(x)| (the factor by which noise on the data can grow in P). Immutable.
 */
public final class SampledPolynomial {

    private final double[] nodes;
    private final double[] data;
    private final double[] curve;
    private final double[] errors;
    private final double maxError;
    private final double maxErrorX;
    private final double lebesgue;

    /**
     * P through (nodes[i], f(nodes[i]) + offsets[i]) at each of {@code xs}, by {@code method}, with
     * the Lebesgue constant {@code lebesgue} of the nodes (see {@link #lebesgue(double[], double[])});
     * {@code xs}, the plotted columns, are at least one.
     * O(n^2) per column iteratively, O(2^n) recursively.
     */
    SampledPolynomial(SampledFunction f, double[] nodes, double[] offsets, double[] xs, Method method,
                      double lebesgue) {
        this.nodes = nodes.clone();
        data = new double[nodes.length];
        for (int i = 0; i < nodes.length; i++) {
            data[i] = f.at(nodes[i]) + offsets[i];
        }
        curve = new double[xs.length];
        Neville.sample(method, this.nodes, data, xs, curve);
        errors = new double[xs.length];
        double largest = 0;
        int worst = 0;
        for (int k = 0; k < xs.length; k++) {
            errors[k] = Math.abs(curve[k] - f.at(xs[k]));
            largest = Math.max(largest, errors[k]);
            if (errors[k] > errors[worst]) {
                worst = k;
            }
        }
        maxError = largest;
        maxErrorX = xs[worst];
        this.lebesgue = lebesgue;
    }

    /**
     * The largest over {@code xs} of sum |w_i(x)|, the Lagrange weights of the nodes at x
     * ({@link Neville#weights}). O(n^2) per x.
     */
    static double lebesgue(double[] nodes, double[] xs) {
        double largest = 0;
        for (double x : xs) {
            double sum = 0;
            for (double w : Neville.weights(nodes, x)) {
                sum += Math.abs(w);
            }
            largest = Math.max(largest, sum);
        }
        return largest;
    }

    public int n() {
        return nodes.length;
    }

    /** Node i, ascending in i. */
    public double node(int i) {
        return nodes[i];
    }

    /** The value P interpolates at node i: f there, plus the sample's offset. */
    public double datum(int i) {
        return data[i];
    }

    /** P at every column; the array is this object's own: read it, do not change it. */
    public double[] curve() {
        return curve;
    }

    /** |P - f| at every column; this object's own array. */
    public double[] errors() {
        return errors;
    }

    /** The largest error over the columns, in f's units. */
    public double maxError() {
        return maxError;
    }

    /** The x of the column where the error is largest (the leftmost of equal ones), in f's units. */
    public double maxErrorX() {
        return maxErrorX;
    }

    /** The nodes' Lebesgue constant over the columns. */
    public double lebesgue() {
        return lebesgue;
    }
}
