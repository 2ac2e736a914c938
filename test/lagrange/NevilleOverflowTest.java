package lagrange;

import static lagrange.NevilleExact.MAX;
import static lagrange.NevilleExact.RELATIVE;
import static lagrange.NevilleExact.assertWeightsExact;
import static lagrange.NevilleExact.exactValue;
import static lagrange.NevilleExact.termMagnitude;
import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;

import lagrange.Neville.Method;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/**
 * Issue 9 section 2: finite input never gets NaN or infinity back, but the correct finite value
 * (here), or an IllegalArgumentException saying that the value overflows the double range
 * ({@link NevilleOverflowRefusalTest}); the weights are in {@link NevilleOverflowWeightsTest}. Each
 * case was NaN or infinite before. Where the answer is a small dyadic rational it must come out
 * exactly; elsewhere it is checked against exact rational arithmetic (BigDecimal) on the very
 * doubles given, to the round-off of the operations: {@link NevilleExact#RELATIVE} of the size of
 * the terms the value is summed from, or for a weight 4n roundings of itself.
 */
class NevilleOverflowTest {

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
    void aLargeButRepresentableExtrapolationIsAnswered() {
        double[] ts = {0, 1, 2};
        double[] ps = {1, 5, 2};
        double t = 1e150;
        // p(t) = 1 + 4t - 7/2 t (t - 1), dominated by -7/2 t^2 = -3.5e300
        assertEveryWay(exactValue(ts, ps, t), ts, ps, t, RELATIVE * termMagnitude(ts, ps, t));
    }
}
