package lagrange;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import lagrange.Neville.Method;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Combinators;
import net.jqwik.api.Example;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import net.jqwik.api.constraints.DoubleRange;
import org.apache.commons.math3.analysis.polynomials.PolynomialFunctionLagrangeForm;

/**
 * Our iterative Neville and the benchmark's peer and reference, commons-math3's
 * PolynomialFunctionLagrangeForm and the barycentric form, compute the same polynomial. Each
 * value is a sum of terms w[i](t) ps[i], whose size is max |ps| times the sum of |w[i](t)|; and
 * Neville's value is a pyramid of blends, each a lerp whose round-off is relative to the values
 * it blends, the pyramid's entries, which may be larger than the terms: an intermediate
 * polynomial is evaluated outside its nodes, and right next to a node (t one ulp from 594, all
 * values 0 but one 0.01: terms of 0.01, entries up to 222, an error of 1.4e-14) the answer is the
 * node's value to round-off. They must agree to 1e-12 of the larger of the two. The nodes are well
 * conditioned: one in each of n equal cells of [0, 600], at least a fifth of a cell from its
 * neighbours, as a user drags them.
 */
class NevilleAgreementTest {

    private static final double TOLERANCE = 1e-12;
    private static final double WIDTH = 600;

    /** Constraints {ts, ps} with n from 2 to 15, beyond the sketch's 10. */
    @Provide
    Arbitrary<double[][]> constraints() {
        return Arbitraries.integers().between(2, 15).flatMap(n -> Combinators.combine(
                Arbitraries.doubles().between(0.1, 0.9).array(double[].class).ofSize(n),
                Arbitraries.doubles().between(-1000, 1000).array(double[].class).ofSize(n))
                .as((offsets, ps) -> {
                    double[] ts = new double[n];
                    for (int i = 0; i < n; i++) {
                        ts[i] = (i + offsets[i]) * (WIDTH / n);
                    }
                    return new double[][] {ts, ps};
                }));
    }

    @Property(tries = 2000)
    void iterativeAgreesWithCommonsMath3AndTheBarycentricForm(
            @ForAll("constraints") double[][] constraints, @ForAll @DoubleRange(min = 0, max = 600) double t) {
        double[] ts = constraints[0];
        double[] ps = constraints[1];
        double ours = Neville.iterative(ts, ps, t);
        double scale = roundOffScale(ts, ps, t);
        assertEquals(new PolynomialFunctionLagrangeForm(ts, ps).value(t), ours, TOLERANCE * scale, "commons-math3");
        assertEquals(new Barycentric(ts, ps).value(t), ours, TOLERANCE * scale, "barycentric");
    }

    /** A whole plot by Neville.sample, as the sketch computes it, against commons-math3. */
    @Property(tries = 200)
    void aSampledPlotAgreesWithCommonsMath3(@ForAll("constraints") double[][] constraints) {
        double[] ts = constraints[0];
        double[] ps = constraints[1];
        double[] columns = new double[(int) WIDTH];
        java.util.Arrays.setAll(columns, x -> x);
        double[] curve = new double[columns.length];
        Neville.sample(Method.ITERATIVE, ts, ps, columns, curve);
        PolynomialFunctionLagrangeForm peer = new PolynomialFunctionLagrangeForm(ts, ps);
        for (int x = 0; x < columns.length; x++) {
            assertEquals(peer.value(x), curve[x], TOLERANCE * roundOffScale(ts, ps, x), "at x = " + x);
        }
    }

    /** The sample jqwik shrank a failure of the terms' bound to: why the bound is the pyramid's. */
    @Example
    void nextToANodeRoundOffIsRelativeToThePyramidsEntries() {
        double[] ts = {4.285714285714286, 49.28571428571428, 90.0, 132.85714285714286, 175.7142857142857,
            218.57142857142853, 261.4285714285714, 304.2857142857142, 347.1428571428571, 389.99999999999994,
            432.85714285714283, 475.71428571428567, 518.5714285714286, 593.9999999999999};
        double[] ps = new double[ts.length];
        ps[8] = 0.01;
        double exact = -4.136265662486999e-14; // 0.01 w[8](594), in exact rational arithmetic
        double ours = Neville.iterative(ts, ps, 594);
        double terms = termMagnitude(ts, ps, 594);
        double pyramid = roundOffScale(ts, ps, 594);
        assertEquals(exact, new PolynomialFunctionLagrangeForm(ts, ps).value(594), 1e-28);
        assertTrue(Math.abs(ours - exact) > TOLERANCE * terms, "beyond the terms' bound");
        assertEquals(exact, ours, TOLERANCE * pyramid, "within the pyramid's");
    }

    /** The larger of the terms' size and the largest entry of Neville's pyramid at t: what round-off is relative to. */
    private static double roundOffScale(double[] ts, double[] ps, double t) {
        double largest = termMagnitude(ts, ps, t);
        for (double[] level : Neville.tableau(ts, ps, t)) {
            for (double entry : level) {
                largest = Math.max(largest, Math.abs(entry));
            }
        }
        return largest;
    }

    /** max |ps| times the sum of |w[i](t)|, the size of the terms the value is summed from. */
    private static double termMagnitude(double[] ts, double[] ps, double t) {
        double largest = 0;
        for (double p : ps) {
            largest = Math.max(largest, Math.abs(p));
        }
        double weights = 0;
        for (double w : Neville.weights(ts, t)) {
            weights += Math.abs(w);
        }
        return largest * weights;
    }
}
