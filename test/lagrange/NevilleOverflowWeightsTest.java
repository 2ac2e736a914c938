package lagrange;

import static lagrange.NevilleExact.ROUNDING;
import static lagrange.NevilleExact.assertWeightsExact;
import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.stream.IntStream;
import org.junit.jupiter.api.Test;

/**
 * Issue 9 section 2, the weights: where the products of Lagrange's weights overflow or underflow,
 * the weights still come out exact, or to 4n roundings of the exact rational weights.
 */
class NevilleOverflowWeightsTest {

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
}
