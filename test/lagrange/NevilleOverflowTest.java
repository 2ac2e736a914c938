package lagrange;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.math.BigDecimal;
import java.math.MathContext;
import java.util.function.Function;
import java.util.stream.IntStream;
import lagrange.Neville.Method;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/**
 * Issue 9 section 2: finite input never gets NaN or infinity back, but the correct finite value,
 * or an IllegalArgumentException saying that the value overflows the double range. Each case was
 * NaN or infinite before. Where the answer is a small dyadic rational it must come out exactly;
 * elsewhere it is checked against exact rational arithmetic (BigDecimal) on the very doubles
 * given, to the round-off of the operations: {@link #RELATIVE} of the size of the terms the value
 * is summed from, or for a weight 4n roundings of itself.
 */
class NevilleOverflowTest {

    private static final double MAX = Double.MAX_VALUE;
    /** The unit round-off of double, 2^-53: each operation errs by at most this, relatively. */
    static final double ROUNDING = Math.ulp(1.0) / 2;
    /** Round-off of a few dozen double operations, relative to the size of the terms. */
    static final double RELATIVE = 1e-12;
    private static final MathContext EXACT_ENOUGH = new MathContext(60);
    private static final String OVERFLOWS = "overflows the double range";

    /** The polynomial's value by every route the class offers, sample both ways and the tableau's apex. */
    private static double[] everyWay(double[] ts, double[] ps, double t) {
        double[] recursively = new double[1];
        double[] iteratively = new double[1];
        Neville.sample(Method.RECURSIVE, ts, ps, new double[] {t}, recursively);
        Neville.sample(Method.ITERATIVE, ts, ps, new double[] {t}, iteratively);
        double[][] tableau = Neville.tableau(ts, ps, t);
        return new double[] {Neville.recursive(ts, ps, t), Neville.iterative(ts, ps, t),
            recursively[0], iteratively[0], tableau[ts.length - 1][0]};
    }

    private static void assertEveryWay(double expected, double[] ts, double[] ps, double t, double delta) {
        for (double value : everyWay(ts, ps, t)) {
            assertEquals(expected, value, delta);
        }
    }

    @ParameterizedTest(name = "nodes 0, h, 2h with h = 2^{0}, t = {1} h")
    @CsvSource({
        // p(t) = 1 + 4u - 7/2 u (u - 1) with u = t / h, through (0, 1), (h, 5), (2h, 2)
        "-1000, 0.5, 3.875",
        "-1000, 1.5, 4.375",
        "-1000, 3, -8",
        "-1000, -1, -10",
        // subnormal spacing, h = Double.MIN_VALUE: t - ts[i] is exact there, and so is s
        "-1074, 0, 1",
        "-1074, 1, 5",
        "-1074, 3, -8",
        "-1073, -1, -10"
    })
    void tinyNodeSpacingGivesTheExactValue(int exponent, double u, double expected) {
        double h = Math.scalb(1.0, exponent);
        assertEveryWay(expected, new double[] {0, h, 2 * h}, new double[] {1, 5, 2}, u * h, 0);
    }

    @ParameterizedTest(name = "P(t) = t through nodes 2^{0} apart, at t = {1}")
    @CsvSource({
        // s = t / h overflows (2^1074 for t = 1), the value s h does not
        "-1074, 1", "-1074, -0.75", "-1074, 1e300", "-1060, 3", "-1000, 1e100"
    })
    void aParameterFarBeyondTinyNodesGivesTheExactValue(int exponent, double t) {
        double h = Math.scalb(1.0, exponent);
        double[] nodes = {0, h, 2 * h};
        assertEveryWay(t, nodes, nodes, t, 0);
        assertEquals(t, Neville.lerp(t, 0, 0, h, h), 0);
    }

    @ParameterizedTest(name = "t = 2^{0}")
    @CsvSource({"-40", "-1074", "0", "-2"})
    void subnormalNodesWithNormalValuesGiveTheExactValue(int exponent) {
        // P(t) = 2^74 t through (0, 0), (2^-1074, 2^-1000), (2^-1073, 2^-999): s overflows for t = 1
        double[] ts = {0, Double.MIN_VALUE, 2 * Double.MIN_VALUE};
        double[] ps = {0, Math.scalb(1.0, -1000), Math.scalb(1.0, -999)};
        double t = Math.scalb(1.0, exponent);
        assertEveryWay(Math.scalb(t, 74), ts, ps, t, 0);
    }

    @ParameterizedTest(name = "{0}")
    @CsvSource(delimiter = ';', value = {
        "values near MAX; 0 1 2; 1.7976931348623157E308 -1.7976931348623157E308 1.7976931348623157E308",
        "subnormal nodes, values near MAX; 0 4.9E-324 1.0E-323; 0.5 1.7976931348623157E308 -1.7976931348623157E308",
        "nodes near MAX; -1.7976931348623157E308 0 1.7976931348623157E308; 1e-300 5 -1.7976931348623157E308",
        "both; -1.7976931348623157E308 4.9E-324 1.7976931348623157E308; 0.25 -1.7976931348623157E308 1.7976931348623157E308"
    })
    void theSlowPathTooPassesExactlyThroughEveryConstraint(String problem, String nodes, String values) {
        double[] ts = NevilleTest.numbers(nodes);
        double[] ps = NevilleTest.numbers(values);
        double[] out = new double[ts.length];
        for (Method method : Method.values()) {
            Neville.sample(method, ts, ps, ts, out);
            assertArrayEquals(ps, out, 0, method.label());
        }
        for (int k = 0; k < ts.length; k++) {
            assertEquals(ps[k], Neville.recursive(ts, ps, ts[k]), 0);
            assertEquals(ps[k], Neville.iterative(ts, ps, ts[k]), 0);
        }
        // (the tableau's other runs, extrapolated to ts[k], may be beyond the double range)
    }

    @Test
    void halfwayTheBlendIsTakenFromItsFirstEnd() {
        // s = 1/2 is blended as a + s (b - a), as documented: with a = 1, b = -2^-53 the difference
        // -1 - 2^-53 rounds to -1 and gives 1/2; from b's end, b - (1 - s)(b - a), 1/2 - 2^-54
        double b = -Math.scalb(1.0, -53);
        assertEquals(0.5, Neville.lerp(0.5, 0, 1, 1, b), 0);
        // and so on the slow path, where nodes +-MAX have a span beyond the double range
        assertEquals(0.5, Neville.lerp(0, -MAX, 1, MAX, b), 0);
    }

    @Test
    void nodes1eMinus300ApartGiveTheExactValueToRoundOff() {
        double[] ts = {0, 1e-300, 2e-300};
        double[] ps = {1, 5, 2};
        for (double t : new double[] {0.5e-300, 1.5e-300, 3e-300}) {
            assertEveryWay(exactValue(ts, ps, t), ts, ps, t, RELATIVE * termMagnitude(ts, ps, t));
            assertWeightsExact(ts, t);
        }
    }

    @Test
    void weightsForTinyNodesAreExactDyadicRationals() {
        // h = 2^-1073 = 2 Double.MIN_VALUE, so that h / 2 is a double too
        for (double h : new double[] {Math.scalb(1.0, -1000), 2 * Double.MIN_VALUE}) {
            double[] ts = {0, h, 2 * h};
            // l0 = (u - 1)(u - 2)/2, l1 = -u(u - 2), l2 = u(u - 1)/2 at u = t / h
            assertArrayEquals(new double[] {1, -3, 3}, Neville.weights(ts, 3 * h), 0);
            assertArrayEquals(new double[] {3.0 / 8, 3.0 / 4, -1.0 / 8}, Neville.weights(ts, h / 2), 0);
        }
    }

    @ParameterizedTest(name = "t = {0}")
    @CsvSource({
        // p(t) = MAX (2t^2 - 4t + 1) through (0, MAX), (1, -MAX), (2, MAX): P12(1/2) = -2 MAX
        "0.5, -0.5", "1.5, -0.5", "0, 1", "1, -1", "2, 1", "0.25, 0.125", "1.75, 0.125"
    })
    void valuesNearTheLargestDoubleGiveTheValue(double t, double multiple) {
        double[] ts = {0, 1, 2};
        double[] ps = {MAX, -MAX, MAX};
        double[] values = {Neville.recursive(ts, ps, t), Neville.iterative(ts, ps, t)};
        for (double value : values) {
            // exact dyadic rationals of MAX, but for the one rounding of the largest term (2 MAX)
            assertEquals(multiple * MAX, value, 2 * Math.ulp(MAX));
        }
    }

    @Test
    void theLineBetweenOppositeLargestValuesIsZeroHalfway() {
        // P(t) = MAX - 2 MAX t: its difference p1 - p0 = -2 MAX overflows, the value does not
        assertEquals(0, Neville.lerp(0.5, 0, MAX, 1, -MAX), 0);
        assertEquals(MAX / 2, Neville.lerp(0.25, 0, MAX, 1, -MAX), 0);
        assertEquals(-MAX, Neville.lerp(1, 0, MAX, 1, -MAX), 0);
        assertOverflows(() -> Neville.lerp(3, 0, MAX, 1, -MAX), "P(t) at t = 3.0");
    }

    @Test
    void aTableauEntryBeyondTheDoubleRangeIsNamed() {
        // the apex is -MAX/2, but P12(1/2) = -2 MAX cannot be answered as a double
        assertOverflows(() -> Neville.tableau(new double[] {0, 1, 2}, new double[] {MAX, -MAX, MAX}, 0.5),
                "tableau[1][1], the polynomial through constraints 1..2");
    }

    @Test
    void nodesNearTheLargestDoubleGiveTheValue() {
        // P(t) = 2 + t / MAX: the node spans 2 MAX overflow, s does not
        double[] ts = {-MAX, 0, MAX};
        double[] ps = {1, 2, 3};
        assertEveryWay(2, ts, ps, 0, 0);
        assertEveryWay(2.5, ts, ps, MAX / 2, 0);
        assertEveryWay(1, ts, ps, -MAX, 0);
        assertEquals(2.5, Neville.lerp(MAX / 2, -MAX, 1, MAX, 3), 0);
        assertWeightsExact(ts, MAX / 2);
        assertWeightsExact(ts, -MAX / 4);
    }

    @Test
    void weightsOf200IntegerNodesAreCorrectThoughTheirProductsOverflow() {
        double[] ts = IntStream.range(0, 200).asDoubleStream().toArray();
        for (double t : new double[] {99.5, 0.25, 150.125, 198.5}) {
            assertWeightsExact(ts, t);
        }
        // the polynomial itself was always fine: P(t) = t through (i, i)
        assertEquals(99.5, Neville.iterative(ts, ts, 99.5), 0);
    }

    @Test
    void weightsOfNodes1e300ApartAreCorrect() {
        double[] ts = {-1e300, 0, 1e300};
        assertWeightsExact(ts, 5e299);
        assertWeightsExact(ts, -3e299);
        // in exact decimals -1/8, 3/4, 3/8: the doubles differ from 10^300 by far less than ulps
        assertArrayEquals(new double[] {-1.0 / 8, 3.0 / 4, 3.0 / 8}, Neville.weights(ts, 5e299), 4 * ROUNDING);
    }

    @Test
    void weightsAreCorrectWhereOnlyOneOfTheirProductsOverflows() {
        // numerators about t^2 = 1e320, denominators about 1e20: weights near 5e299
        assertWeightsExact(new double[] {0, 1e10, 2e10}, 1e160);
        // numerators about 1e200, denominators about 2e400: weights near 5e-201
        assertWeightsExact(new double[] {-1e200, 0, 1e200}, 1);
    }

    @Test
    void aValueBeyondTheDoubleRangeIsRefusedSayingSo() {
        double[] ts = {0, 1, 2};
        double[] ps = {1, 5, 2};
        // p(t) = 1 + 4t - 7/2 t (t - 1) is about -3.5e400 at t = 1e200
        assertOverflows(() -> Neville.recursive(ts, ps, 1e200), "P(t) at t = 1.0E200");
        assertOverflows(() -> Neville.iterative(ts, ps, 1e200), "P(t) at t = 1.0E200");
        assertOverflows(() -> Neville.tableau(ts, ps, 1e200), "tableau[2][0], the polynomial through constraints 0..2");
        for (Method method : Method.values()) {
            assertOverflows(() -> Neville.sample(method, ts, ps, new double[] {0, 1e200}, new double[2]),
                    "P(t) at t = 1.0E200");
        }
        // the weights, about t^2 / 2 = 5e399
        assertOverflows(() -> Neville.weights(ts, 1e200), "w[0] at t = 1.0E200");
        // and the nodes 1e-300 apart far from t: about -3.5 (t / 1e-300)^2
        assertOverflows(() -> Neville.iterative(new double[] {0, 1e-300, 2e-300}, ps, 1), "P(t) at t = 1.0");
        assertOverflows(() -> Neville.recursive(new double[] {0, 1e-300, 2e-300}, ps, 1), "P(t) at t = 1.0");
    }

    @Test
    void aLargeButRepresentableExtrapolationIsAnswered() {
        double[] ts = {0, 1, 2};
        double[] ps = {1, 5, 2};
        double t = 1e150;
        // p(t) = 1 + 4t - 7/2 t (t - 1), dominated by -7/2 t^2 = -3.5e300
        assertEveryWay(exactValue(ts, ps, t), ts, ps, t, RELATIVE * termMagnitude(ts, ps, t));
    }

    private static void assertOverflows(Runnable call, String subject) {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, call::run);
        assertTrue(e.getMessage().contains(subject) && e.getMessage().contains(OVERFLOWS), e.getMessage());
    }

    /**
     * Each weight to 4n roundings of itself: n - 1 differences and n - 1 products above, as many
     * below, and one division.
     */
    private static void assertWeightsExact(double[] ts, double t) {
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
