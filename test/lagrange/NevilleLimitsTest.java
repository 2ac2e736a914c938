package lagrange;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.time.Duration;
import java.util.stream.IntStream;
import lagrange.Neville.Method;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.junit.jupiter.params.provider.EnumSource;

/** The stated limits of Neville's API and the arguments it refuses, each with its reason. */
class NevilleLimitsTest {

    /** The lecture's n = 3 example: P(t) = 1 + 4t - 11/6 t (t - 1) through (0, 1), (1, 5), (3, 2). */
    private static final double[] TS = {0, 1, 3};
    private static final double[] PS = {1, 5, 2};

    /** Far longer than the recursion takes at its limit, far shorter than 2^40 calls take. */
    private static final Duration SOON = Duration.ofSeconds(10);

    @Test
    void recursiveTakesUpToItsLimitAndAgreesWithIterativeThere() {
        int n = Neville.MAX_RECURSIVE_NODES;
        double[] ts = IntStream.range(0, n).mapToDouble(i -> i).toArray();
        double[] ps = IntStream.range(0, n).mapToDouble(i -> i % 3).toArray();
        assertEquals(Neville.iterative(ts, ps, 4.5), Neville.recursive(ts, ps, 4.5), 0);
    }

    @ParameterizedTest
    @CsvSource({"21", "40"})
    void recursiveRefusesMoreNodesThanItsLimitPointingToIterative(int n) {
        double[] ts = IntStream.range(0, n).mapToDouble(i -> i).toArray();
        double[] ps = ts.clone();
        IllegalArgumentException e = assertTimeoutPreemptively(SOON,
                () -> assertThrows(IllegalArgumentException.class, () -> Neville.recursive(ts, ps, 0.5)));
        assertTrue(e.getMessage().contains(n + " nodes") && e.getMessage().contains("MAX_RECURSIVE_NODES = 20")
                && e.getMessage().contains("use iterative"), e.getMessage());
        IllegalArgumentException sampled = assertThrows(IllegalArgumentException.class,
                () -> Neville.sample(Method.RECURSIVE, ts, ps, new double[] {0.5}, new double[1]));
        assertEquals(e.getMessage(), sampled.getMessage());
        // the same polynomial, P(t) = t, in O(n^2)
        assertEquals(0.5, Neville.iterative(ts, ps, 0.5), 0);
        double[] out = new double[1];
        Neville.sample(Method.ITERATIVE, ts, ps, new double[] {0.5}, out);
        assertEquals(0.5, out[0], 0);
    }

    @Test
    void sampleRefusesANullMethod() {
        assertMessage("method is null", () -> Neville.sample(null, TS, PS, new double[] {2}, new double[1]));
    }

    @Test
    void sampleRefusesAnOutThatIsTheNodesOrTheValues() {
        double[] ts = TS.clone();
        double[] ps = PS.clone();
        assertMessage("out is the same array as ps", () -> Neville.sample(Method.ITERATIVE, ts, ps, new double[] {2, 2, 2}, ps));
        assertMessage("out is the same array as ts", () -> Neville.sample(Method.RECURSIVE, ts, ps, new double[] {2, 2, 2}, ts));
        // refused before anything was written
        assertArrayEquals(TS, ts, 0);
        assertArrayEquals(PS, ps, 0);
    }

    @ParameterizedTest
    @EnumSource(Method.class)
    void sampleMayWriteOverItsParameters(Method method) {
        double[] at = {2, 0.5, 3, -1};
        double[] expected = {16.0 / 3, Neville.iterative(TS, PS, 0.5), 2, Neville.iterative(TS, PS, -1)};
        Neville.sample(method, TS, PS, at, at);
        assertArrayEquals(expected, at, Math.ulp(16.0 / 3));
    }

    @Test
    void sampleRefusesNullParameters() {
        assertMessage("at is null", () -> Neville.sample(Method.ITERATIVE, TS, PS, null, new double[1]));
    }

    @Test
    void lerpNamesEachNonFiniteArgument() {
        assertMessage("t0 is NaN", () -> Neville.lerp(0, Double.NaN, 2, 1, 3));
        assertMessage("p0 is -Infinity", () -> Neville.lerp(0, 0, Double.NEGATIVE_INFINITY, 1, 3));
        assertMessage("t1 is Infinity", () -> Neville.lerp(0, 0, 2, Double.POSITIVE_INFINITY, 3));
    }

    @Test
    void weightsNameANonFiniteParameter() {
        assertMessage("t is NaN", () -> Neville.weights(new double[] {0, 1}, Double.NaN));
        assertMessage("t is Infinity", () -> Neville.weights(new double[] {0, 1}, Double.POSITIVE_INFINITY));
    }

    private static void assertMessage(String expected, Runnable call) {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, call::run);
        assertTrue(e.getMessage().contains(expected), e.getMessage());
    }
}
