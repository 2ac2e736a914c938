package lagrange;

/**
 * Neville's tableau in {@link ScaledDouble}s: the slow path of {@link Neville}, taken only where
 * the doubles end in an infinity or NaN from finite input. That happens where a number on the way
 * does not fit a double though the answer may: nodes so close (1e-300 or Double.MIN_VALUE apart)
 * that a weight s overflows, values near Double.MAX_VALUE whose difference overflows, nodes so far
 * apart that their own difference does ({@link #spansFit}).
 *
 * <p>Every entry is the blend of {@link Neville#tableau} with the same operations in the same
 * order; a ScaledDouble rounds as a double but carries its own exponent, so where the doubles do
 * fit, the numbers are the same.
 */
final class ScaledTableau {

    private static final double HALF = 0.5;

    private ScaledTableau() {
    }

    /**
     * Whether every difference of two nodes is a finite double, as the fast blends need (an
     * infinite tj - ti would give s = 0, silently): the largest, max - min, is. O(n).
     */
    static boolean spansFit(double[] ts) {
        double min = ts[0];
        double max = ts[0];
        for (double node : ts) {
            min = Math.min(min, node);
            max = Math.max(max, node);
        }
        return Double.isFinite(max - min);
    }

    /**
     * {@code tableau[j][i]}, the value at t of the polynomial through constraints i..i+j (see
     * {@link Neville#tableau}). O(n^2) time and space; inputs checked by the caller, and untouched.
     */
    static ScaledDouble[][] of(double[] ts, double[] ps, double t) {
        int n = ps.length;
        ScaledDouble[][] tableau = new ScaledDouble[n][];
        tableau[0] = new ScaledDouble[n];
        for (int i = 0; i < n; i++) {
            tableau[0][i] = ScaledDouble.of(ps[i]);
        }
        for (int j = 1; j < n; j++) {
            ScaledDouble[] below = tableau[j - 1];
            tableau[j] = new ScaledDouble[n - j];
            for (int i = 0; i < n - j; i++) {
                tableau[j][i] = blend(below[i], below[i + 1], t, ts[i], ts[i + j]);
            }
        }
        return tableau;
    }

    /**
     * The tableau rounded to doubles, as {@link Neville#tableau} answers it.
     *
     * @throws IllegalArgumentException naming the first entry that overflows the double range
     */
    static double[][] inDoubles(double[] ts, double[] ps, double t) {
        ScaledDouble[][] scaled = of(ts, ps, t);
        double[][] tableau = new double[ps.length][];
        tableau[0] = ps.clone();
        for (int j = 1; j < ps.length; j++) {
            tableau[j] = new double[ps.length - j];
            for (int i = 0; i < tableau[j].length; i++) {
                tableau[j][i] = scaled[j][i].toDouble();
                if (!Double.isFinite(tableau[j][i])) {
                    throw Validation.overflow("tableau[" + j + "][" + i + "], the polynomial through constraints "
                            + i + ".." + (i + j) + ",", t);
                }
            }
        }
        return tableau;
    }

    /**
     * The polynomial's value at t, the apex of the tableau.
     *
     * @throws IllegalArgumentException if the value overflows the double range
     */
    static double value(double[] ts, double[] ps, double t) {
        double value = of(ts, ps, t)[ps.length - 1][0].toDouble();
        if (!Double.isFinite(value)) {
            throw Validation.overflow("P(t)", t);
        }
        return value;
    }

    /**
     * Neville's blend from the nearer end, (1 - s) a + s b with s = (t - ti) / (tj - ti): a + s (b - a)
     * for s up to 1/2, else b - (1 - s)(b - a), exactly a at t = ti, b at t = tj, a when a == b.
     */
    private static ScaledDouble blend(ScaledDouble a, ScaledDouble b, double t, double ti, double tj) {
        ScaledDouble s = ScaledDouble.difference(t, ti).over(ScaledDouble.difference(tj, ti));
        ScaledDouble d = b.minus(a);
        // comparing the rounded s, as the doubles do: scalb is monotonic, 1/2 representable
        return s.toDouble() <= HALF ? a.plus(s.times(d)) : b.minus(ScaledDouble.ONE.minus(s).times(d));
    }
}
