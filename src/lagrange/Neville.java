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
 * exactly ps[k], and {@link #recursive}, {@link #iterative} and {@link #tableau} perform the same
 * operations on the same numbers: they agree to the last bit.
 *
 * <p>Finite input never gets a NaN or an infinity back: where a double on the way would overflow
 * (nodes 1e-300 or Double.MIN_VALUE apart, values near Double.MAX_VALUE, nodes near
 * +-Double.MAX_VALUE) the blends are redone with a separate exponent ({@link ScaledTableau}),
 * rounding as doubles would; where the answer itself is beyond Double.MAX_VALUE, an
 * {@link IllegalArgumentException} says that it overflows the double range.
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

    /**
     * The most nodes {@link #recursive} accepts. Its 2^n - 1 calls take about 2 ms at n = 20 and
     * double with every node (n = 40 was measured at 1.6 hours), so 20 keeps one evaluation
     * within milliseconds and a 600-column plot within a second; the sketch needs 10. Beyond it,
     * {@link #iterative} gives the same value in O(n^2).
     */
    public static final int MAX_RECURSIVE_NODES = 20;

    private Neville() {
    }

    /**
     * The lecture's P(t, t0, P0, t1, P1): the line through (t0, p0) and (t1, p1) at t,
     * {@code (t1 - t)/(t1 - t0) * p0 + (t - t0)/(t1 - t0) * p1}. O(1).
     *
     * @throws IllegalArgumentException if an argument is NaN or infinite, or t0 == t1, or the
     *     value overflows the double range
     */
    public static double lerp(double t, double t0, double p0, double t1, double p1) {
        // t is checked, by that name, in iterative
        Validation.requireFinite(t0, "t0");
        Validation.requireFinite(p0, "p0");
        Validation.requireFinite(t1, "t1");
        Validation.requireFinite(p1, "p1");
        if (t0 == t1) {
            throw new IllegalArgumentException("t0 and t1 are equal (" + t0 + "): no line through two points at one t");
        }
        // the polynomial through two constraints, with its answers for what a double cannot hold
        return iterative(new double[] {t0, t1}, new double[] {p0, p1}, t);
    }

    /**
     * The lecture's recursive form, {@code f(i,t,j)}: the polynomial through constraints i..j is
     * ps[i] when i == j, else the blend of f(i,t,j-1) and f(i+1,t,j) with weight
     * {@code s = (t - ts[i]) / (ts[j] - ts[i])}. Returns f(0,t,n-1).
     *
     * <p>Cost: as written the recursion recomputes shared sub-runs, 2^n - 1 calls for n nodes,
     * so it is exponential in n, and limited to {@link #MAX_RECURSIVE_NODES} nodes (the sketch
     * allows at most 10). Where a double overflows on the way, the value is recomputed with
     * the same blends in {@link ScaledTableau}, in O(n^2).
     *
     * @throws IllegalArgumentException for bad nodes or values (see the class comment), a
     *     non-finite t, more than {@link #MAX_RECURSIVE_NODES} nodes, or a value that overflows
     *     the double range
     */
    public static double recursive(double[] ts, double[] ps, double t) {
        Validation.requireNodes(ts, ps);
        Validation.requireFinite(t, "t");
        Validation.requireRecursiveSize(ts.length);
        if (ScaledTableau.spansFit(ts)) {
            double value = f(ts, ps, 0, t, ts.length - 1);
            if (Double.isFinite(value)) {
                return value;
            }
        }
        return ScaledTableau.value(ts, ps, t);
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
     * @throws IllegalArgumentException for bad nodes or values (see the class comment), a
     *     non-finite t, or a value that overflows the double range
     */
    public static double iterative(double[] ts, double[] ps, double t) {
        Validation.requireNodes(ts, ps);
        Validation.requireFinite(t, "t");
        if (ScaledTableau.spansFit(ts)) {
            double value = update(ts, ps.clone(), t);
            if (Double.isFinite(value)) {
                return value;
            }
        }
        return ScaledTableau.value(ts, ps, t);
    }

    /**
     * Neville's whole tableau at t: {@code tableau[j][i]} is the value at t of the polynomial
     * through constraints i..i+j, for j = 0..n-1 and i = 0..n-1-j. Row 0 is a copy of ps; row j,
     * of n - j entries, blends row j-1:
     * {@code tableau[j][i] = ((ts[i+j] - t) tableau[j-1][i] + (t - ts[i]) tableau[j-1][i+1]) / (ts[i+j] - ts[i])}.
     * In Goldman's names, tableau[1][0] is P01(t), tableau[1][1] is P12(t), tableau[2][0] is
     * P012(t); the apex tableau[n-1][0] is P(t), bit for bit the value of {@link #iterative} and
     * {@link #recursive}, since every entry is the same blend of the same numbers.
     *
     * <p>Cost: O(n^2) time and space.
     *
     * @throws IllegalArgumentException for bad nodes or values (see the class comment), a
     *     non-finite t, or an entry that overflows the double range
     */
    public static double[][] tableau(double[] ts, double[] ps, double t) {
        Validation.requireNodes(ts, ps);
        Validation.requireFinite(t, "t");
        int n = ts.length;
        double[][] tableau = new double[n][];
        tableau[0] = ps.clone();
        for (int j = 1; j < n; j++) {
            tableau[j] = new double[n - j];
            for (int i = 0; i < n - j; i++) {
                tableau[j][i] = blend(tableau[j - 1][i], tableau[j - 1][i + 1], (t - ts[i]) / (ts[i + j] - ts[i]));
            }
        }
        // every entry leads to the apex, and an infinity or NaN, once in, stays to the end
        if (ScaledTableau.spansFit(ts) && Double.isFinite(tableau[n - 1][0])) {
            return tableau;
        }
        return ScaledTableau.inDoubles(ts, ps, t);
    }

    /**
     * Evaluates the polynomial at every parameter of {@code at} into {@code out}, with the chosen
     * method: the inputs are checked once. The iterative method blends all samples round by round
     * ({@link SampleRounds}: for each round j and each i, one loop over the samples, which the JIT
     * vectorises), each sample with exactly the operations of {@link #iterative}, so that every
     * sample is bit for bit {@link #iterative}'s and {@link #recursive}'s, exact at the nodes; its
     * rows are reused per thread, so plotting allocates nothing per sample. {@code out} may be
     * {@code at} itself (each parameter is read before its sample is written), not ts or ps.
     * Cost: O(n^2) per sample iteratively, O(2^n) recursively.
     *
     * @throws IllegalArgumentException for a null method, bad nodes or values, a null or
     *     non-finite parameter in {@code at}, {@code out} null, shorter than {@code at} or the
     *     same array as ts or ps, more than {@link #MAX_RECURSIVE_NODES} nodes recursively, or a
     *     sample that overflows the double range (then out is written up to that sample)
     */
    public static void sample(Method method, double[] ts, double[] ps, double[] at, double[] out) {
        Validation.requireMethod(method);
        Validation.requireNodes(ts, ps);
        Validation.requireSamples(at, out, ts, ps);
        boolean recursively = method == Method.RECURSIVE;
        if (recursively) {
            Validation.requireRecursiveSize(ts.length);
        }
        boolean spansFit = ScaledTableau.spansFit(ts);
        if (spansFit && !recursively) {
            SampleRounds.sample(ts, ps, at, out);
            return;
        }
        int last = ts.length - 1;
        for (int k = 0; k < at.length; k++) {
            double t = at[k];
            // NaN stands for what the doubles cannot answer: the scaled tableau does
            double value = spansFit ? f(ts, ps, 0, t, last) : Double.NaN;
            out[k] = Double.isFinite(value) ? value : ScaledTableau.value(ts, ps, t);
        }
    }

    /**
     * The Lagrange weights at t: w[i] = prod over k != i of (t - ts[k]) / (ts[i] - ts[k]), so that
     * P(t) = sum of w[i] * ps[i] for any values ps. Numerator and denominator are each multiplied
     * out before the one division, so weights that are ratios of small integers come out correctly
     * rounded (for nodes -2, -1, 1, 2 at t = 0: -1/6, 2/3, 2/3, -1/6); where a product would
     * overflow (200 nodes, nodes 1e300 apart) it keeps its own exponent ({@link LagrangeWeights}).
     * O(n^2).
     *
     * @throws IllegalArgumentException for bad nodes (see the class comment), a non-finite t, or
     *     a weight that overflows the double range
     */
    public static double[] weights(double[] ts, double t) {
        Validation.requireNodes(ts);
        Validation.requireFinite(t, "t");
        double[] w = new double[ts.length];
        for (int i = 0; i < ts.length; i++) {
            w[i] = LagrangeWeights.weight(ts, i, t);
            if (!Double.isFinite(w[i])) {
                throw Validation.overflow("w[" + i + "]", t);
            }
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
     * {@link CatmullRom}'s pyramid blends with it too, for the same three reasons.
     */
    static double blend(double a, double b, double s) {
        return s <= 0.5 ? a + s * (b - a) : b - (1 - s) * (b - a);
    }
}
