package lagrange;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.Arrays;
import java.util.List;
import lagrange.Neville.Method;
import net.jqwik.api.Example;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.DoubleRange;
import net.jqwik.api.constraints.IntRange;
import net.jqwik.api.constraints.Size;
import net.jqwik.api.constraints.UniqueElements;

/**
 * {@code Neville.sample} blends all samples round by round ({@link SampleRounds}), yet every
 * sample is bit for bit {@code iterative}'s (and {@code recursive}'s): at random distinct nodes in
 * any order, random values, and parameters ascending (the split into runs of each blend formula),
 * descending and shuffled (the blend that chooses per sample), the nodes among them.
 */
class NevilleSamplePropertiesTest {

    private static double[] doubles(List<Double> list) {
        return list.stream().mapToDouble(Double::doubleValue).toArray();
    }

    /** The same double, to the bit: -0.0 is not 0.0. */
    private static void sameBits(double expected, double actual, String what) {
        assertEquals(Double.doubleToRawLongBits(expected), Double.doubleToRawLongBits(actual),
                what + ": " + expected + " and " + actual);
    }

    private static void agrees(double[] ts, double[] ps, double[] at) {
        double[] out = new double[at.length];
        Neville.sample(Method.ITERATIVE, ts, ps, at, out);
        for (int k = 0; k < at.length; k++) {
            sameBits(Neville.iterative(ts, ps, at[k]), out[k], "sample " + k + " at " + at[k]);
            if (ts.length <= 12) {
                sameBits(Neville.recursive(ts, ps, at[k]), out[k], "recursive at " + at[k]);
            }
        }
    }

    @Property(tries = 300)
    void everySampleIsIterativesToTheBit(
            @ForAll @Size(min = 1, max = 40) @UniqueElements List<@DoubleRange(min = -1000, max = 1000) Double> nodes,
            @ForAll @Size(40) List<@DoubleRange(min = -1000, max = 1000) Double> values,
            @ForAll @Size(max = 120) List<@DoubleRange(min = -1200, max = 1200) Double> parameters,
            @ForAll @IntRange(min = 0, max = 2) int order) {
        double[] ts = doubles(nodes);
        double[] ps = Arrays.copyOf(doubles(values), ts.length);
        double[] at = new double[parameters.size() + ts.length];
        System.arraycopy(doubles(parameters), 0, at, 0, parameters.size());
        System.arraycopy(ts, 0, at, parameters.size(), ts.length);
        if (order > 0) {
            Arrays.sort(at);
        }
        if (order == 2) {
            for (int k = 0; k < at.length / 2; k++) {
                double swap = at[k];
                at[k] = at[at.length - 1 - k];
                at[at.length - 1 - k] = swap;
            }
        }
        agrees(ts, ps, at);
    }

    @Property(tries = 100)
    void theNodesAreInterpolatedExactly(
            @ForAll @Size(min = 1, max = 40) @UniqueElements List<@DoubleRange(min = -1, max = 1) Double> nodes,
            @ForAll @Size(40) List<@DoubleRange(min = -1e6, max = 1e6) Double> values) {
        double[] ts = doubles(nodes);
        double[] ps = Arrays.copyOf(doubles(values), ts.length);
        double[] at = ts.clone();
        Arrays.sort(at);
        double[] out = new double[at.length];
        Neville.sample(Method.ITERATIVE, ts, ps, at, out);
        for (int k = 0; k < at.length; k++) {
            int node = Arrays.asList(nodes.toArray(new Double[0])).indexOf(at[k]);
            sameBits(ps[node], out[k], "at node " + node);
        }
    }

    /** More samples than one pass holds: the blocks meet without a seam; the output may be the input. */
    @Example
    void manyAscendingSamplesInPlace() {
        double[] ts = Nodes.chebyshev(25, 0, 1);
        double[] ps = new double[ts.length];
        Arrays.setAll(ps, i -> Math.sin(7 * ts[i]) - (i % 3 == 0 ? -0.0 : 0.0));
        double[] at = new double[2 * SampleRounds.BLOCK + 17];
        Arrays.setAll(at, k -> -0.1 + 1.2 * k / (at.length - 1));
        double[] expected = Arrays.stream(at).map(t -> Neville.iterative(ts, ps, t)).toArray();
        Neville.sample(Method.ITERATIVE, ts, ps, at, at);
        for (int k = 0; k < at.length; k++) {
            sameBits(expected[k], at[k], "sample " + k);
        }
    }

    /** Where the doubles overflow on the way, each such sample takes the scaled tableau, as iterative does. */
    @Example
    void overflowOnTheWayFallsBackPerSample() {
        agrees(new double[] {0, 1e-300, 2e-300}, new double[] {1, 2, 4}, new double[] {-1e-300, 0, 0.5e-300, 1.5e-300, 2e-300});
        agrees(new double[] {0, 1, 2}, new double[] {Double.MAX_VALUE, -Double.MAX_VALUE, Double.MAX_VALUE},
                new double[] {0, 0.5, 1, 1.5, 2});
    }

    @Example
    void aSampleThatOverflowsIsRefusedWithTheSamplesBeforeItWritten() {
        double[] ts = {0, 1};
        double[] ps = {0, Double.MAX_VALUE};
        double[] at = {0.5, 1, 3, 0.25};
        double[] out = new double[at.length];
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> Neville.sample(Method.ITERATIVE, ts, ps, at, out));
        assertEquals(true, e.getMessage().contains("overflows the double range"), e.getMessage());
        assertEquals(Double.MAX_VALUE / 2, out[0], 0);
        assertEquals(Double.MAX_VALUE, out[1], 0);
        assertEquals(0, out[3], 0);
    }

    /**
     * At s = 1/2 exactly the two ends of the blend differ in the last bit (0.1 + 0.3 is
     * 0.4, 0.7 - 0.3 is 0.39999999999999997): the midpoints take the near end's formula, as in
     * iterative, in every order of the parameters.
     */
    @Example
    void atTheMidpointOfTwoNodesTheNearEndsFormulaIsTaken() {
        assertEquals(0.4, 0.1 + 0.5 * (0.7 - 0.1), 0);
        assertEquals(0.39999999999999997, 0.7 - 0.5 * (0.7 - 0.1), 0);
        double[] ts = {0, 1, 3};
        double[] ps = {0.1, 0.7, 0.3};
        agrees(ts, ps, new double[] {0.25, 0.5, 1.5, 2});
        agrees(ts, ps, new double[] {2, 1.5, 0.5, 0.25});
        agrees(new double[] {3, 1, 0}, new double[] {0.3, 0.7, 0.1}, new double[] {0.25, 0.5, 1.5, 2});
        double[] out = new double[2];
        Neville.sample(Method.ITERATIVE, new double[] {0, 1}, new double[] {0.1, 0.7}, new double[] {0.5, 0.25}, out);
        assertEquals(0.4, out[0], 0);
        Neville.sample(Method.ITERATIVE, new double[] {0, 1}, new double[] {0.1, 0.7}, new double[] {0.25, 0.5}, out);
        assertEquals(0.4, out[1], 0);
        Neville.sample(Method.ITERATIVE, new double[] {1, 0}, new double[] {0.7, 0.1}, new double[] {0.25, 0.5}, out);
        assertEquals(0.39999999999999997, out[1], 0, "from node 1, the near end of nodes ordered 1, 0");
    }

    /** A thread's first plot makes its rows: n + 1 of them, the last for the parameters. */
    @Example
    void aFreshThreadsFirstPlotIsRightToo() throws InterruptedException {
        Throwable[] failure = new Throwable[1];
        Thread fresh = new Thread(() -> {
            try {
                agrees(new double[] {0, 1, 2, 4, 5}, new double[] {1, -2, 3, 0.5, 7}, new double[] {0, 0.5, 1.5, 3, 4.5});
            } catch (Throwable t) {
                failure[0] = t;
            }
        });
        fresh.start();
        fresh.join();
        assertEquals(null, failure[0]);
    }
}
