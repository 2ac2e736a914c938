package lagrange.lesson;

import static org.junit.jupiter.api.Assertions.assertEquals;

import lagrange.Neville;
import org.junit.jupiter.api.Test;

class CommonDenominatorTest {

    @Test
    void practiceFoursWeightsAreNinthsOfSixteen() {
        // P(0) through t = -3, -1, 1, 3: (-A + 9B + 9C - D)/16
        assertEquals("(-1, 9, 9, -1)/16", CommonDenominator.of(Neville.weights(new double[] {-3, -1, 1, 3}, 0)));
        // drawn as the example does, at x = 300 + 50 t
        assertEquals("(-1, 9, 9, -1)/16", CommonDenominator.of(Neville.weights(new double[] {150, 250, 350, 450}, 300)));
    }

    @Test
    void practiceThreesWeightsAreSixths() {
        // P(0) through t = -2, -1, 1, 2: -1/6, 2/3, 2/3, -1/6
        assertEquals("(-1, 4, 4, -1)/6", CommonDenominator.of(Neville.weights(new double[] {-2, -1, 1, 2}, 0)));
        assertEquals("(-1, 4, 4, -1)/6", CommonDenominator.of(Neville.weights(new double[] {100, 200, 400, 500}, 300)));
    }

    @Test
    void wholeWeightsNeedNoDenominatorAndHalvesTwo() {
        assertEquals("(0, 1, 0)", CommonDenominator.of(Neville.weights(new double[] {0, 1, 2}, 1)));
        assertEquals("(1, 1)/2", CommonDenominator.of(new double[] {0.5, 0.5}));
        assertEquals("(3, 6, -1)/8", CommonDenominator.of(Neville.weights(new double[] {0, 1, 2}, 0.5)));
    }

    @Test
    void weightsThatAreNoSmallFractionAreDecimals() {
        assertEquals("(0.3333, 0.6667)", CommonDenominator.of(new double[] {1 / 3.0 + 1e-9, 2 / 3.0 - 1e-9}));
        assertEquals("(0.1000, NaN)", CommonDenominator.of(new double[] {0.1, Double.NaN}));
        // each a fraction, but no common denominator up to 1024: 1/997 and 1/991
        assertEquals("(0.001003, 0.001009)", CommonDenominator.of(new double[] {1.0 / 997, 1.0 / 991}));
        assertEquals(1024, CommonDenominator.denominator(1.0 / 1024));
        assertEquals(0, CommonDenominator.denominator(1.0 / 1025));
        assertEquals(0, CommonDenominator.denominator(Double.POSITIVE_INFINITY));
    }
}
