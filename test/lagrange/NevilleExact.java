package lagrange;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.math.BigDecimal;
import java.math.MathContext;
import java.util.function.Function;

/**
 * What the overflow tests share: the double range's edge, and Lagrange's weights in exact rational
 * arithmetic (BigDecimal) on the very doubles given, to check the computed weights against.
 */
final class NevilleExact {

    static final double MAX = Double.MAX_VALUE;
    /** The unit round-off of double, 2^-53: each operation errs by at most this, relatively. */
    static final double ROUNDING = Math.ulp(1.0) / 2;
    private static final MathContext EXACT_ENOUGH = new MathContext(60);

    private NevilleExact() {
    }

    /**
     * Each weight to 4n roundings of itself: n - 1 differences and n - 1 products above, as many
     * below, and one division.
     */
    static void assertWeightsExact(double[] ts, double t) {
        double[] w = Neville.weights(ts, t);
        for (int i = 0; i < ts.length; i++) {
            double exact = exactWeight(ts, i, t).doubleValue();
            assertEquals(exact, w[i], 4 * ts.length * ROUNDING * Math.abs(exact), "w[" + i + "]");
        }
    }

    /** prod over k != i of (t - ts[k]) / (ts[i] - ts[k]), in exact rationals of the doubles given. */
    static BigDecimal exactWeight(double[] ts, int i, double t) {
        BigDecimal numerator = BigDecimal.ONE;
        BigDecimal denominator = BigDecimal.ONE;
        Function<Double, BigDecimal> exact = BigDecimal::new;
        for (int k = 0; k < ts.length; k++) {
            if (k != i) {
                numerator = numerator.multiply(exact.apply(t).subtract(exact.apply(ts[k])));
                denominator = denominator.multiply(exact.apply(ts[i]).subtract(exact.apply(ts[k])));
            }
        }
        return numerator.divide(denominator, EXACT_ENOUGH);
    }
}
