package lagrange;

import static org.junit.jupiter.api.Assertions.assertEquals;

import lagrange.Neville.Method;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Combinators;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import net.jqwik.api.constraints.DoubleRange;
import org.apache.commons.math3.analysis.polynomials.PolynomialFunctionLagrangeForm;

/**
 * Our iterative Neville and the benchmark's peer and reference, commons-math3's
 * PolynomialFunctionLagrangeForm and the barycentric form, compute the same polynomial. Each
 * value is a sum of terms w[i](t) ps[i], so round-off is relative to their magnitude,
 * max |ps| times the sum of |w[i](t)|: they must agree to 1e-12 of that. The nodes are well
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
        double scale = termMagnitude(ts, ps, t);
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
            assertEquals(peer.value(x), curve[x], TOLERANCE * termMagnitude(ts, ps, x), "at x = " + x);
        }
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
