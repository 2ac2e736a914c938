package lagrange;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.function.IntFunction;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.junit.jupiter.params.provider.ValueSource;

class NodesTest {

    @Test
    void equispacedNodesAreTheGridEndsIncluded() {
        // [-1, 1] in steps of 1/2; [0, 10] in steps of 2.5
        assertArrayEquals(new double[] {-1, -0.5, 0, 0.5, 1}, Nodes.equispaced(5, -1, 1), 0);
        assertArrayEquals(new double[] {0, 2.5, 5, 7.5, 10}, Nodes.equispaced(5, 0, 10), 0);
        assertArrayEquals(new double[] {3, 7}, Nodes.equispaced(2, 3, 7), 0);
        assertArrayEquals(new double[] {5}, Nodes.equispaced(1, 3, 7), 0);
    }

    @ParameterizedTest
    @ValueSource(ints = {2, 3, 11, 21, 40, 101})
    void equispacedNodesEndExactlyAtTheEndsAndAreSymmetric(int n) {
        double[] x = Nodes.equispaced(n, -1, 1);
        assertEquals(-1, x[0], 0);
        assertEquals(1, x[n - 1], 0);
        for (int k = 0; k < n; k++) {
            assertEquals(-x[n - 1 - k], x[k], 0, "symmetric to the bit");
            // x_k = a + k (b - a)/(n - 1), to round-off
            assertEquals(-1 + 2.0 * k / (n - 1), x[k], 1e-15);
        }
    }

    /** x_k = (a + b)/2 + (b - a)/2 cos((2k + 1) pi / (2n)), returned ascending: node n-1-k first. */
    @ParameterizedTest
    @CsvSource({"1, -1, 1", "2, -1, 1", "11, -1, 1", "21, -1, 1", "40, 0, 600", "7, 10, 11"})
    void chebyshevNodesAreTheirFormulaAscending(int n, double a, double b) {
        double[] x = Nodes.chebyshev(n, a, b);
        assertEquals(n, x.length);
        for (int k = 0; k < n; k++) {
            double formula = (a + b) / 2 + (b - a) / 2 * Math.cos((2 * k + 1) * Math.PI / (2 * n));
            assertEquals(formula, x[n - 1 - k], 1e-15 * Math.max(Math.abs(a), Math.abs(b)), "x_" + k);
            assertTrue(x[k] > a && x[k] < b, "inside the open interval");
            if (k > 0) {
                assertTrue(x[k - 1] < x[k], "ascending");
            }
        }
    }

    @Test
    void elevenChebyshevNodesOnMinusOneOneAreTheCosines() {
        // the middle node is cos(pi/2), within round-off of 0; the ends cos(pi/22) from 1
        double[] x = Nodes.chebyshev(11, -1, 1);
        assertEquals(0, x[5], 1e-15);
        assertEquals(Math.cos(Math.PI / 22), x[10], 0);
        assertEquals(-Math.cos(Math.PI / 22), x[0], 1e-15);
    }

    /** A polynomial of degree < n through either node set is reproduced to round-off. */
    @ParameterizedTest
    @ValueSource(ints = {2, 4, 8, 11, 16})
    void aPolynomialOfDegreeBelowNIsReproducedAtBothNodeSets(int n) {
        // p(x) = sum over d < n of (d + 1) x^d / 2^d, degree n - 1
        java.util.function.DoubleUnaryOperator p = x -> {
            double value = 0;
            for (int d = n - 1; d >= 0; d--) {
                value = value * x / 2 + (d + 1);
            }
            return value;
        };
        for (IntFunction<double[]> nodes : java.util.List.<IntFunction<double[]>>of(
                m -> Nodes.equispaced(m, -1, 1), m -> Nodes.chebyshev(m, -1, 1))) {
            double[] ts = nodes.apply(n);
            double[] ps = java.util.Arrays.stream(ts).map(p).toArray();
            double[] at = new double[201];
            java.util.Arrays.setAll(at, k -> -1 + k / 100.0);
            double[] out = new double[at.length];
            Neville.sample(Neville.Method.ITERATIVE, ts, ps, at, out);
            for (int k = 0; k < at.length; k++) {
                // the values are below 2n and the weights sum to at most ~30 in magnitude here
                assertEquals(p.applyAsDouble(at[k]), out[k], 1e-12 * n * n, "at " + at[k]);
            }
        }
    }

    @Test
    void badCountsAndIntervalsAreRefusedByName() {
        assertTrue(assertThrows(IllegalArgumentException.class, () -> Nodes.equispaced(0, 0, 1)).getMessage()
                .contains("n is 0"));
        assertTrue(assertThrows(IllegalArgumentException.class, () -> Nodes.chebyshev(-3, 0, 1)).getMessage()
                .contains("n is -3"));
        assertTrue(assertThrows(IllegalArgumentException.class, () -> Nodes.chebyshev(3, 1, 1)).getMessage()
                .contains("[1.0, 1.0] is empty"));
        assertTrue(assertThrows(IllegalArgumentException.class, () -> Nodes.equispaced(3, 2, 1)).getMessage()
                .contains("is empty"));
        assertTrue(assertThrows(IllegalArgumentException.class, () -> Nodes.equispaced(3, Double.NaN, 1)).getMessage()
                .contains("a is NaN"));
        assertTrue(assertThrows(IllegalArgumentException.class, () -> Nodes.chebyshev(3, 0, Double.POSITIVE_INFINITY))
                .getMessage().contains("b is Infinity"));
        assertTrue(assertThrows(IllegalArgumentException.class, () -> Nodes.equispaced(3, -Double.MAX_VALUE,
                Double.MAX_VALUE)).getMessage().contains("wider than a double"));
        assertTrue(assertThrows(IllegalArgumentException.class, () -> Nodes.equispaced(5, 1, Math.nextUp(1.0)))
                .getMessage().contains("too short for 5 distinct nodes"));
        assertTrue(assertThrows(IllegalArgumentException.class, () -> Nodes.chebyshev(5, 1, Math.nextUp(1.0)))
                .getMessage().contains("too short"));
    }
}
