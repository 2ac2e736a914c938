package lagrange;

/**
 * Lagrange interpolation by Neville's algorithm, as in the lecture: the unique polynomial P of
 * degree at most n-1 with P(ts[i]) = ps[i] for the n constraints, evaluated at a parameter t by
 * blending linear interpolations of ever longer runs of constraints.
 *
 * <p>Nodes {@code ts} may come in any order but must be finite and distinct; values {@code ps}
 * must be finite; the arrays must be non-empty and of the same length. Every public method checks
 * this and throws an {@link IllegalArgumentException} naming the problem and the index. Inputs are
 * never modified.
 *
 * <p>Every blend is evaluated from its nearer end (see {@link #blend}), so that P(ts[k]) is
 * exactly ps[k], and {@link #recursive} and {@link #iterative} perform the same operations on the
 * same numbers: they agree to the last bit.
 */
public final class Neville {

    /** Which of the lecture's two implementations evaluates the polynomial. */
    public enum Method {
        RECURSIVE, ITERATIVE;

        /** The lower-case name shown to users, "recursive" or "iterative". */
        public String label() {
            return name().toLowerCase(java.util.Locale.ROOT);
        }
    }

    private Neville() {
    }

    /**
     * The lecture's P(t, t0, P0, t1, P1): the line through (t0, p0) and (t1, p1) at t,
     * {@code (t1 - t)/(t1 - t0) * p0 + (t - t0)/(t1 - t0) * p1}. O(1).
     *
     * @throws IllegalArgumentException if an argument is NaN or infinite, or t0 == t1
     */
    public static double lerp(double t, double t0, double p0, double t1, double p1) {
        Validation.requireFinite(t, "t");
        Validation.requireFinite(t0, "t0");
        Validation.requireFinite(p0, "p0");
        Validation.requireFinite(t1, "t1");
        Validation.requireFinite(p1, "p1");
        if (t0 == t1) {
            throw new IllegalArgumentException("t0 and t1 are equal (" + t0 + "): no line through two points at one t");
        }
        return blend(p0, p1, (t - t0) / (t1 - t0));
    }

    /**
     * The lecture's recursive form, {@code f(i,t,j)}: the polynomial through constraints i..j is
     * ps[i] when i == j, else the blend of f(i,t,j-1) and f(i+1,t,j) with weight
     * {@code s = (t - ts[i]) / (ts[j] - ts[i])}. Returns f(0,t,n-1).
     *
     * <p>Cost: as written the recursion recomputes shared sub-runs, 2^n - 1 calls for n nodes,
     * so it is exponential in n; use it for small n (the sketch allows at most 10).
     *
     * @throws IllegalArgumentException for bad nodes or values (see the class comment) or a
     *     non-finite t
     */
    public static double recursive(double[] ts, double[] ps, double t) {
        Validation.requireNodes(ts, ps);
        Validation.requireFinite(t, "t");
        return f(ts, ps, 0, t, ts.length - 1);
    }

    /**
     * The lecture's iterative form: one array F, a copy of ps, updated in place from the top down,
     * {@code F[i] = ((t - T[i-j]) F[i] - (t - T[i]) F[i-1]) / (T[i] - T[i-j])} for
     * j = 1..n-1 and i = n-1 down to j, written as the blend of F[i-1] and F[i] with weight
     * {@code (t - T[i-j]) / (T[i] - T[i-j])}. After round j, F[i] holds the polynomial through
     * constraints i-j..i; returns F[n-1].
     *
     * <p>Cost: O(n^2) per evaluation, one array of n doubles.
     *
     * @throws IllegalArgumentException for bad nodes or values (see the class comment) or a
     *     non-finite t
     */
    public static double iterative(double[] ts, double[] ps, double t) {
        Validation.requireNodes(ts, ps);
        Validation.requireFinite(t, "t");
        return update(ts, ps.clone(), t);
    }

    /**
     * Evaluates the polynomial at every parameter of {@code at} into {@code out}, with the chosen
     * method: the inputs are checked once, and the iterative method reuses one scratch array, so
     * plotting allocates nothing per sample. Cost: O(n^2) per sample iteratively, O(2^n)
     * recursively.
     *
     * @throws IllegalArgumentException for bad nodes or values, a null or non-finite parameter
     *     in {@code at}, or {@code out} null or shorter than {@code at}
     */
    public static void sample(Method method, double[] ts, double[] ps, double[] at, double[] out) {
        Validation.requireNodes(ts, ps);
        if (at == null || out == null) {
            throw new IllegalArgumentException((at == null ? "at" : "out") + " is null");
        }
        Validation.requireFinite(at, "at");
        if (out.length < at.length) {
            throw new IllegalArgumentException(
                    "out has " + out.length + " places for " + at.length + " samples");
        }
        int last = ts.length - 1;
        double[] scratch = new double[ps.length];
        for (int k = 0; k < at.length; k++) {
            if (method == Method.RECURSIVE) {
                out[k] = f(ts, ps, 0, at[k], last);
            } else {
                System.arraycopy(ps, 0, scratch, 0, ps.length);
                out[k] = update(ts, scratch, at[k]);
            }
        }
    }

    /**
     * The Lagrange weights at t: w[i] = prod over k != i of (t - ts[k]) / (ts[i] - ts[k]), so that
     * P(t) = sum of w[i] * ps[i] for any values ps. Numerator and denominator are each multiplied
     * out before the one division, so weights that are ratios of small integers come out correctly
     * rounded (for nodes -2, -1, 1, 2 at t = 0: -1/6, 2/3, 2/3, -1/6). O(n^2).
     *
     * @throws IllegalArgumentException for bad nodes (see the class comment) or a non-finite t
     */
    public static double[] weights(double[] ts, double t) {
        Validation.requireNodes(ts);
        Validation.requireFinite(t, "t");
        double[] w = new double[ts.length];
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
        return w;
    }

    /** The lecture's f(i,t,j), unchecked. */
    private static double f(double[] ts, double[] ps, int i, double t, int j) {
        if (i == j) {
            return ps[i];
        }
        double s = (t - ts[i]) / (ts[j] - ts[i]);
        return blend(f(ts, ps, i, t, j - 1), f(ts, ps, i + 1, t, j), s);
    }

    /** The lecture's one-array update on F (overwritten), unchecked; returns F[n-1]. */
    private static double update(double[] ts, double[] F, double t) {
        int n = F.length;
        for (int j = 1; j < n; j++) {
            for (int i = n - 1; i >= j; i--) {
                F[i] = blend(F[i - 1], F[i], (t - ts[i - j]) / (ts[i] - ts[i - j]));
            }
        }
        return F[n - 1];
    }

    /**
     * (1 - s) a + s b, computed from the nearer end: a + s (b - a) for s up to 1/2, else
     * b - (1 - s)(b - a). This is exactly a at s = 0, exactly b at s = 1 and exactly a when
     * a == b, the three cases that make the polynomial pass exactly through its constraints.
     */
    private static double blend(double a, double b, double s) {
        return s <= 0.5 ? a + s * (b - a) : b - (1 - s) * (b - a);
    }
}
