package lagrange.samples;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.Arrays;
import java.util.function.DoubleUnaryOperator;
import lagrange.Neville;
import lagrange.Nodes;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/**
 * Runge's phenomenon in numbers, computed here from the function on a grid finer than the
 * plot's (10,001 points), not copied: the largest error of the polynomial through Runge's
 * function at n nodes, and the nodes' Lebesgue constant; then the mode's own figures, over its
 * plotted columns, agree to a few parts in a thousand (the columns miss the peak by a fraction
 * of a column).
 */
class RungeFiguresTest {

    private static final DoubleUnaryOperator RUNGE = x -> 1 / (1 + 25 * x * x);
    private static final double[] GRID = grid(10_001);

    private static double[] grid(int points) {
        double[] xs = new double[points];
        Arrays.setAll(xs, k -> -1 + 2.0 * k / (points - 1));
        return xs;
    }

    private static double[] nodes(NodeSet set, int n) {
        return set == NodeSet.EQUISPACED ? Nodes.equispaced(n, -1, 1) : Nodes.chebyshev(n, -1, 1);
    }

    static double maxError(double[] ts, double[] xs) {
        double[] ps = Arrays.stream(ts).map(RUNGE).toArray();
        double largest = 0;
        for (double x : xs) {
            largest = Math.max(largest, Math.abs(Neville.iterative(ts, ps, x) - RUNGE.applyAsDouble(x)));
        }
        return largest;
    }

    /** max over x of sum |l_i(x)|, each l_i the product of (x - t_k)/(t_i - t_k) written out. */
    static double lebesgue(double[] ts, double[] xs) {
        double largest = 0;
        for (double x : xs) {
            double sum = 0;
            for (int i = 0; i < ts.length; i++) {
                double l = 1;
                for (int k = 0; k < ts.length; k++) {
                    l *= k == i ? 1 : (x - ts[k]) / (ts[i] - ts[k]);
                }
                sum += Math.abs(l);
            }
            largest = Math.max(largest, sum);
        }
        return largest;
    }

    /** The figures, found independently: 1.92 / 0.109 at 11 nodes, 59.8 / 0.015 at 21. */
    @ParameterizedTest(name = "{0} nodes, {1}")
    @CsvSource({"11, EQUISPACED, 1.916, 29.9", "11, CHEBYSHEV, 0.109, 2.49", "21, EQUISPACED, 59.8, 0",
        "21, CHEBYSHEV, 0.0153, 0"})
    void theLargestErrorAndLebesgueConstantAreRunges(int n, NodeSet set, double error, double lebesgue) {
        double[] ts = nodes(set, n);
        double found = maxError(ts, GRID);
        assertEquals(error, found, 0.005 * error, "max error");
        if (lebesgue > 0) {
            assertEquals(lebesgue, lebesgue(ts, GRID), 0.005 * lebesgue, "Lebesgue constant");
        }
        FunctionSamples mode = new FunctionSamples(new lagrange.mode.Area(10, 122, 590, 524));
        assertEquals("", mode.restore(new SamplesState(SampledFunction.RUNGE, set, n, Neville.Method.ITERATIVE,
                java.util.List.of())));
        SampledPolynomial p = mode.polynomial();
        // the plot's columns are a subset of [-1, 1]: its maximum is at most the fine grid's, and near it
        assertEquals(found, p.maxError(), 0.003 * found, "the mode's max error over its columns");
        assertEquals(maxError(ts, mode.columns()), p.maxError(), 1e-12 * found, "over the same columns");
        assertEquals(lebesgue(ts, mode.columns()), p.lebesgue(), 1e-12 * p.lebesgue());
    }
}
