package lagrange;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.math.BigDecimal;
import java.math.MathContext;
import java.util.function.Function;

/**
 * What the overflow and tableau tests share: the double range's edge, and Lagrange's weights and
 * form in exact rational arithmetic (BigDecimal) on the very doubles given, to check the computed
 * weights and values against.
 */
final class NevilleExact {

    static final double MAX = Double.MAX_VALUE;
    /** The unit round-off of double, 2^-53: each operation errs by at most this, relatively. */
    static final double ROUNDING = Math.ulp(1.0) / 2;
    /** Round-off of a few dozen double operations, relative to the size of the terms. */
    static final double RELATIVE = 1e-12;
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

    /** max |ps| times the sum of the exact |w[i](t)|, the size of the terms P(t) is summed from. */
    static double termMagnitude(double[] ts, double[] ps, double t) {
        double largest = 0;
        double weights = 0;
        for (int i = 0; i < ts.length; i++) {
            largest = Math.max(largest, Math.abs(ps[i]));
            weights += exactWeight(ts, i, t).abs().doubleValue();
        }
        return largest * weights;
    }

    /** The Lagrange form sum of ps[i] w[i](t), in exact rationals: the polynomial's closed form. */
    static double exactValue(double[] ts, double[] ps, double t) {
        BigDecimal sum = BigDecimal.ZERO;
        for (int i = 0; i < ts.length; i++) {
            sum = sum.add(new BigDecimal(ps[i]).multiply(exactWeight(ts, i, t)));
        }
        return sum.doubleValue();
    }
}
