package lagrange;

/**
 * The iterative Neville update for many parameters of one node set at once, round by round:
 * for each round j and each i, one loop over the samples, {@code F[i][k] = blend(F[i-1][k],
 * F[i][k], (at[k] - ts[i-j]) / (ts[i] - ts[i-j]))}. Each sample gets exactly the operations of
 * {@link Neville#iterative}, in the same order, so the apexes agree to the bit; but the loop over
 * the samples has no dependence between its steps, and the JIT runs it on vector registers,
 * divisions included.
 *
 * <p>Neville's blend picks its formula by the weight (from the nearer end, see
 * {@link Neville#iterative}), a choice the JIT does not vectorise. Where the parameters ascend,
 * as a plot's columns do, the weight of one blend is monotonic in k (a rounded difference and a
 * rounded quotient are monotonic in t), so the samples split into one run with each formula,
 * found by bisection, and each run is a loop without a choice. Other parameters take the choice
 * per sample, still round by round.
 *
 * <p>The rows are kept per thread and reused, at most {@link #BLOCK} samples a row, so that a
 * plot allocates nothing once its thread has sampled one of that size.
 */
final class SampleRounds {

    /** Samples per pass: a full-screen plot's 1,920 columns in one, the rows bounded for any count. */
    static final int BLOCK = 2048;

    private static final double HALF = 0.5;

    private static final ThreadLocal<double[][]> ROWS = ThreadLocal.withInitial(() -> new double[0][]);

    private SampleRounds() {
    }

    /**
     * out[k] = {@link Neville#iterative}(ts, ps, at[k]) for every k, to the bit: the apex where it
     * is finite, else the {@link ScaledTableau}'s value, as there. Inputs checked by the caller,
     * whose node spans fit a double; out may be at (a block's parameters are read before its
     * samples are written). O(n^2) per sample.
     *
     * @throws IllegalArgumentException for a sample that overflows the double range (out is then
     *     written up to that sample)
     */
    static void sample(double[] ts, double[] ps, double[] at, double[] out) {
        int n = ps.length;
        double[][] rows = rows(n + 1, Math.min(BLOCK, at.length));
        // the block's parameters in a row of their own: the JIT vectorises loops whose arrays
        // share one index, not at[base + k] beside row[k]
        double[] parameters = rows[n];
        for (int base = 0; base < at.length; base += BLOCK) {
            int length = Math.min(BLOCK, at.length - base);
            System.arraycopy(at, base, parameters, 0, length);
            for (int i = 0; i < n; i++) {
                java.util.Arrays.fill(rows[i], 0, length, ps[i]);
            }
            boolean ascending = ascending(parameters, length);
            for (int j = 1; j < n; j++) {
                for (int i = n - 1; i >= j; i--) {
                    round(rows[i - 1], rows[i], parameters, length, ts[i - j], ts[i], ascending);
                }
            }
            double[] apexes = rows[n - 1];
            for (int k = 0; k < length; k++) {
                // an infinity or NaN on the way stays to the apex: the doubles could not answer
                out[base + k] = Double.isFinite(apexes[k]) ? apexes[k] : ScaledTableau.value(ts, ps, parameters[k]);
            }
        }
    }

    /** This thread's rows, grown to at least n rows of {@code length}. */
    private static double[][] rows(int n, int length) {
        double[][] rows = ROWS.get();
        if (rows.length < n || rows[0].length < length) {
            int width = Math.max(length, rows.length == 0 ? 0 : rows[0].length);
            rows = new double[Math.max(n, rows.length)][width];
            ROWS.set(rows);
        }
        return rows;
    }

    private static boolean ascending(double[] at, int length) {
        for (int k = 1; k < length; k++) {
            if (!(at[k - 1] <= at[k])) {
                return false;
            }
        }
        return true;
    }

    /** One blend of every sample: row[k] from below[k] and row[k], with the nodes tLow and tHigh. */
    private static void round(double[] below, double[] row, double[] at, int length,
                              double tLow, double tHigh, boolean ascending) {
        double span = tHigh - tLow;
        if (!ascending) {
            for (int k = 0; k < length; k++) {
                double a = below[k];
                double b = row[k];
                double s = (at[k] - tLow) / span;
                row[k] = s <= HALF ? a + s * (b - a) : b - (1 - s) * (b - a);
            }
            return;
        }
        // with ascending t the weight ascends when span > 0 and descends when span < 0
        boolean nearFirst = span > 0;
        int split = split(at, length, tLow, span, nearFirst);
        if (nearFirst) {
            fromNear(below, row, at, 0, split, tLow, span);
            fromFar(below, row, at, split, length, tLow, span);
        } else {
            fromFar(below, row, at, 0, split, tLow, span);
            fromNear(below, row, at, split, length, tLow, span);
        }
    }

    /** The first k whose weight is (at most 1/2) != nearFirst, by bisection; length if none. */
    private static int split(double[] at, int length, double tLow, double span, boolean nearFirst) {
        int low = 0;
        int high = length;
        while (low < high) {
            int middle = (low + high) >>> 1;
            if ((at[middle] - tLow) / span <= HALF == nearFirst) {
                low = middle + 1;
            } else {
                high = middle;
            }
        }
        return low;
    }

    /** The blend a + s (b - a), for weights s up to 1/2. */
    private static void fromNear(double[] below, double[] row, double[] at, int from, int to,
                                 double tLow, double span) {
        for (int k = from; k < to; k++) {
            double a = below[k];
            double s = (at[k] - tLow) / span;
            row[k] = a + s * (row[k] - a);
        }
    }

    /** The blend b - (1 - s)(b - a), for weights s above 1/2. */
    private static void fromFar(double[] below, double[] row, double[] at, int from, int to,
                                double tLow, double span) {
        for (int k = from; k < to; k++) {
            double b = row[k];
            double s = (at[k] - tLow) / span;
            row[k] = b - (1 - s) * (b - below[k]);
        }
    }
}
