package lagrange.lesson;

import lagrange.mode.Decimals;
import lagrange.mode.PortableMath;

/**
 * Weights written as the lecture's practice problems answer them: over their common denominator
 * when each is a small fraction, (-1, 9, 9, -1)/16; else as decimals. A weight is taken as p/q
 * only when p/q is the double nearest it (or within a few units of its last place, as a sum of
 * products is), so that no rounded weight is ever shown as exact.
 */
public final class CommonDenominator {

    /** The largest denominator looked for: the practice problems' are 6 and 16. */
    static final int LARGEST = 1024;
    /** Units in the last place that a weight computed by Neville's blends may be off its fraction. */
    static final double ULPS = 8;
    /** Significant digits of a weight that is no small fraction: 0.1376. */
    private static final int SIGNIFICANT = 4;

    private CommonDenominator() {
    }

    /** "(-1, 9, 9, -1)/16", "(-1, 4, 4, -1)/6", or the decimals "(0.1376, ...)"; a single denominator 1 is left out. */
    public static String of(double[] weights) {
        long common = 1;
        long[] denominators = new long[weights.length];
        for (int i = 0; i < weights.length; i++) {
            denominators[i] = denominator(weights[i]);
            if (denominators[i] == 0) {
                return decimals(weights);
            }
            common = common / gcd(common, denominators[i]) * denominators[i];
            if (common > LARGEST) {
                return decimals(weights);
            }
        }
        StringBuilder text = new StringBuilder("(");
        for (int i = 0; i < weights.length; i++) {
            text.append(i == 0 ? "" : ", ").append(PortableMath.round(weights[i] * common));
        }
        return text.append(common == 1 ? ")" : ")/" + common).toString();
    }

    /** The smallest q up to LARGEST with w = p/q to round-off, or 0 when there is none. */
    static long denominator(double w) {
        if (!Double.isFinite(w)) {
            return 0;
        }
        for (long q = 1; q <= LARGEST; q++) {
            double p = PortableMath.rint(w * q);
            if (Math.abs(p / q - w) <= ULPS * PortableMath.ulp(Math.max(1, Math.abs(w)))) {
                return q;
            }
        }
        return 0;
    }

    private static long gcd(long a, long b) {
        return b == 0 ? a : gcd(b, a % b);
    }

    private static String decimals(double[] weights) {
        StringBuilder text = new StringBuilder("(");
        for (int i = 0; i < weights.length; i++) {
            text.append(i == 0 ? "" : ", ").append(Decimals.general(weights[i], SIGNIFICANT));
        }
        return text.append(")").toString();
    }
}
