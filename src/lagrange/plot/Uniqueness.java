package lagrange.plot;

import java.util.List;
import lagrange.Neville;
import lagrange.Neville.Method;

/**
 * The lecture's uniqueness, computed and not written in: there is one polynomial of degree
 * n - 1 through n points, so every way of computing it must give the same values. At every
 * plotted sample this compares the recursive form with the iterative one (to the bit), and both
 * with the weighted sum of the Lagrange weights, sum_i w_i(t) y_i ({@link Neville#weights}), to
 * round-off; and checks that the weights sum to 1 (the constant 1 is its own interpolant). Cost:
 * O(2^n + n^2) per sample, once when made.
 */
public final class Uniqueness {

    private final int samples;
    private final int differing;
    private final double largestSumDifference;
    private final double largestWeightError;

    /** Compares the three forms through the constraints (ts[i], ys[i]) at every one of {@code columns}. */
    Uniqueness(double[] ts, double[] ys, double[] columns) {
        this(ts, ys, columns, sampled(Method.RECURSIVE, ts, ys, columns), sampled(Method.ITERATIVE, ts, ys, columns));
    }

    private static double[] sampled(Method method, double[] ts, double[] ys, double[] columns) {
        double[] values = new double[columns.length];
        Neville.sample(method, ts, ys, columns, values);
        return values;
    }

    /**
     * Compares given recursive and iterative samples with each other and with the weighted sum:
     * the checks themselves, which tests feed with samples that do differ, as the two forms never do.
     */
    Uniqueness(double[] ts, double[] ys, double[] columns, double[] recursive, double[] iterative) {
        int differ = 0;
        double sumDifference = 0;
        double weightError = 0;
        for (int x = 0; x < columns.length; x++) {
            if (Double.doubleToLongBits(recursive[x]) != Double.doubleToLongBits(iterative[x])) {
                differ++;
            }
            double[] w = Neville.weights(ts, columns[x]);
            double weighted = 0;
            double sum = 0;
            for (int i = 0; i < w.length; i++) {
                weighted += w[i] * ys[i];
                sum += w[i];
            }
            sumDifference = Math.max(sumDifference, Math.abs(weighted - recursive[x]));
            weightError = Math.max(weightError, Math.abs(sum - 1));
        }
        samples = columns.length;
        differing = differ;
        largestSumDifference = sumDifference;
        largestWeightError = weightError;
    }

    /** How many samples were compared: every plotted column. */
    public int samples() {
        return samples;
    }

    /** At how many samples the recursive and the iterative values differ in any bit: 0. */
    public int differing() {
        return differing;
    }

    /** The largest |sum_i w_i(t) y_i - P(t)| over the samples: round-off. */
    public double largestSumDifference() {
        return largestSumDifference;
    }

    /** The largest |sum_i w_i(t) - 1| over the samples: round-off. */
    public double largestWeightError() {
        return largestWeightError;
    }

    /** The panel's lines, each a computed number with what it shows. */
    public List<String> lines() {
        return List.of(
                "One polynomial of degree n - 1 through n points: every way to compute it agrees.",
                "recursive f(0,t,n-1) and iterative F[n-1] at all " + samples + " plotted samples: "
                        + differing + (differing == 1 ? " differs" : " differ") + " in any bit",
                "the weighted sum w0(t) y0 + w1(t) y1 + ...: largest difference from them "
                        + ShortNumbers.decimal(largestSumDifference) + " (round-off)",
                "the weights sum to 1: largest |w0(t) + w1(t) + ... - 1| = " + ShortNumbers.decimal(largestWeightError),
                "Proof: two such polynomials differ by one of degree <= n - 1 with n roots: it is 0.");
    }
}
