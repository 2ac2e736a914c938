package lagrange;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import lagrange.Neville.Method;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.junit.jupiter.params.provider.EnumSource;

class NevilleTest {

    /** Round-off of a few dozen double operations, relative to the size of the terms. */
    private static final double RELATIVE = 1e-12;

    @ParameterizedTest(name = "p(t) = {0} at nodes {1}, t = {2}")
    @CsvSource(delimiter = ';', value = {
        // p(t) = 7: one node gives a constant
        "7; 3; -40",
        // p(t) = 2t - 1
        "-1 2; 0 1; 0.25",
        // p(t) = 2t^2 + 5t - 3, nodes in any order
        "-3 5 2; 2 -1 0; 0.5",
        "-3 5 2; -1 0 2; 3.75",
        // p(t) = t^3 - 2t + 1
        "1 -2 0 1; -2 -1 1 2; 0",
        "1 -2 0 1; 0.5 3 -2.5 1; 1.7",
        // p(t) = (t - 1)(t - 2)(t - 3)(t + 4) = t^4 - 2t^3 - 13t^2 + 38t - 24
        "-24 38 -13 -2 1; 0 1 2 3 4; 2.5",
        // p(t) = t^5 - t, extrapolated beyond the nodes
        "0 -1 0 0 0 1; -1 -0.5 0 0.5 1 1.5; 2",
        // the lecture's window scale: p(t) = 300 + t/2 - t^2/1000 over pixel columns
        "300 0.5 -0.001; 10 200 590; 433"
    })
    void reproducesThePolynomialOfDegreeNFromNPlusOneNodes(String coefficients, String nodes, double t) {
        double[] c = numbers(coefficients);
        double[] ts = numbers(nodes);
        double[] ps = Arrays.stream(ts).map(x -> horner(c, x)).toArray();
        double expected = horner(c, t);
        double tolerance = RELATIVE * Math.max(1, termSize(c, t));
        assertEquals(expected, Neville.recursive(ts, ps, t), tolerance);
        assertEquals(expected, Neville.iterative(ts, ps, t), tolerance);
        assertEquals(expected, dot(Neville.weights(ts, t), ps), tolerance);
    }

    @ParameterizedTest
    @CsvSource({
        // P(t) = P0 + (t - t0)/(t1 - t0) (P1 - P0)
        "0.5, 0, 10, 1, 20, 15",
        "3, 1, 5, 5, -3, 1",
        "-1, 0, 0, 2, 4, -2",
        "2, 2, 7, 6, 9, 7",
        "6, 2, 7, 6, 9, 9"
    })
    void lerpIsTheLineThroughTwoPoints(double t, double t0, double p0, double t1, double p1, double expected) {
        assertEquals(expected, Neville.lerp(t, t0, p0, t1, p1), 1e-15);
    }

    @Test
    void practiceProblemOneMovesAtConstantSpeed() {
        // A particle at A = 3 when t = a = 1 and at B = 11 when t = b = 5: P(t) = A + (t - a)/(b - a) (B - A)
        for (double t = 1; t <= 5; t += 0.5) {
            assertEquals(3 + (t - 1) / 4 * 8, Neville.lerp(t, 1, 3, 5, 11), 1e-15);
        }
    }

    @Test
    void practiceProblemThreeCubicSmoothingWeightsAreExact() {
        // P(0) from P(-2) = A, P(-1) = B, P(1) = C, P(2) = D
        assertArrayEquals(new double[] {-1.0 / 6, 2.0 / 3, 2.0 / 3, -1.0 / 6},
                Neville.weights(new double[] {-2, -1, 1, 2}, 0), 0);
    }

    @Test
    void practiceProblemFourCubicSubdivisionWeightsAreExact() {
        // P(0) from P(-3) = A, P(-1) = B, P(1) = C, P(3) = D
        assertArrayEquals(new double[] {-1.0 / 16, 9.0 / 16, 9.0 / 16, -1.0 / 16},
                Neville.weights(new double[] {-3, -1, 1, 3}, 0), 0);
    }

    @Test
    void passesExactlyThroughEveryConstraintOfTheLecture() {
        double[] ts = {10, 100, 200, 400, 590};
        double[] ys = {500, 300, 200, 400, 300};
        for (int k = 0; k < ts.length; k++) {
            assertEquals(ys[k], Neville.recursive(ts, ys, ts[k]), 0);
            assertEquals(ys[k], Neville.iterative(ts, ys, ts[k]), 0);
            double[] w = Neville.weights(ts, ts[k]);
            for (int i = 0; i < w.length; i++) {
                assertEquals(i == k ? 1 : 0, w[i], 0);
            }
        }
    }

    @ParameterizedTest
    @EnumSource(Method.class)
    void sampleFillsEverySampleAsTheSingleEvaluationWould(Method method) {
        double[] ts = {10, 100, 200, 400, 590};
        double[] ys = {500, 300, 200, 400, 300};
        double[] at = {0, 10, 55.5, 300, 599};
        double[] out = new double[at.length];
        Neville.sample(method, ts, ys, at, out);
        for (int k = 0; k < at.length; k++) {
            assertEquals(Neville.iterative(ts, ys, at[k]), out[k], 0);
        }
    }

    @Test
    void inputsAreNeverModified() {
        double[] ts = {3, 1, 2};
        double[] ps = {4, 5, 6};
        Neville.recursive(ts, ps, 0.5);
        Neville.iterative(ts, ps, 0.5);
        Neville.weights(ts, 0.5);
        Neville.sample(Method.ITERATIVE, ts, ps, new double[] {0, 1}, new double[2]);
        assertArrayEquals(new double[] {3, 1, 2}, ts, 0);
        assertArrayEquals(new double[] {4, 5, 6}, ps, 0);
    }

    @ParameterizedTest(name = "{0}")
    @CsvSource(delimiter = ';', value = {
        "empty; ; ; 0; empty",
        "lengths differ; 1 2 3; 1 2; 0; 3 nodes but ps has 2",
        "NaN node; 1 NaN 3; 1 2 3; 0; ts[1] is NaN",
        "infinite node; 1 2 Infinity; 1 2 3; 0; ts[2] is Infinity",
        "equal nodes; 1 2 3 2; 1 2 3 4; 0; ts[1] and ts[3] are equal",
        "NaN value; 1 2 3; 1 NaN 3; 0; ps[1] is NaN",
        "NaN t; 1 2 3; 1 2 3; NaN; is NaN: it must be a finite number"
    })
    void badInputIsRefusedWithAMessageNamingTheProblem(String problem, String nodes, String values,
            double t, String expectedMessage) {
        double[] ts = numbers(nodes);
        double[] ps = numbers(values);
        for (Runnable call : new Runnable[] {
            () -> Neville.recursive(ts, ps, t),
            () -> Neville.iterative(ts, ps, t),
            () -> Neville.sample(Method.RECURSIVE, ts, ps, new double[] {t}, new double[1])
        }) {
            IllegalArgumentException e = assertThrows(IllegalArgumentException.class, call::run);
            assertTrue(e.getMessage().contains(expectedMessage), e.getMessage());
        }
    }

    @Test
    void weightsLerpAndSampleRefuseBadInputNamingIt() {
        assertMessage("empty", () -> Neville.weights(new double[0], 0));
        assertMessage("ts[0] and ts[1] are equal", () -> Neville.weights(new double[] {1, 1}, 0));
        assertMessage("ts (the nodes) is null", () -> Neville.weights(null, 0));
        assertMessage("t0 and t1 are equal", () -> Neville.lerp(0, 1, 2, 1, 3));
        assertMessage("t is NaN", () -> Neville.lerp(Double.NaN, 0, 2, 1, 3));
        assertMessage("p1 is Infinity", () -> Neville.lerp(0, 0, 2, 1, Double.POSITIVE_INFINITY));
        assertMessage("ts (the nodes) is null", () -> Neville.recursive(null, new double[] {1}, 0));
        assertMessage("ps (the values) is null", () -> Neville.iterative(new double[] {1}, null, 0));
        assertMessage("out has 2 places for 3 samples", () -> Neville.sample(Method.ITERATIVE,
                new double[] {1, 2}, new double[] {1, 2}, new double[3], new double[2]));
        assertMessage("at[1] is NaN", () -> Neville.sample(Method.ITERATIVE,
                new double[] {1, 2}, new double[] {1, 2}, new double[] {0, Double.NaN}, new double[2]));
        assertMessage("out is null", () -> Neville.sample(Method.ITERATIVE,
                new double[] {1, 2}, new double[] {1, 2}, new double[1], null));
    }

    @Test
    void methodsAreLabelledForUsers() {
        assertEquals("recursive", Method.RECURSIVE.label());
        assertEquals("iterative", Method.ITERATIVE.label());
    }

    private static void assertMessage(String expected, Runnable call) {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, call::run);
        assertTrue(e.getMessage().contains(expected), e.getMessage());
    }

    static double[] numbers(String spaced) {
        if (spaced == null || spaced.isBlank()) {
            return new double[0];
        }
        return Arrays.stream(spaced.trim().split("\\s+")).mapToDouble(Double::parseDouble).toArray();
    }

    /** c[0] + c[1] t + c[2] t^2 + ... */
    static double horner(double[] c, double t) {
        double sum = 0;
        for (int k = c.length - 1; k >= 0; k--) {
            sum = sum * t + c[k];
        }
        return sum;
    }

    /** The size of the largest term, the scale against which round-off is measured. */
    private static double termSize(double[] c, double t) {
        double size = 0;
        for (int k = 0; k < c.length; k++) {
            size = Math.max(size, Math.abs(c[k] * Math.pow(t, k)));
        }
        return size;
    }

    private static double dot(double[] a, double[] b) {
        double sum = 0;
        for (int i = 0; i < a.length; i++) {
            sum += a[i] * b[i];
        }
        return sum;
    }
}
