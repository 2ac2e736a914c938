package lagrange.plot;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

class ShortNumbersTest {

    @ParameterizedTest
    @CsvSource({
        "300, 300",
        "-12, -12",
        "0, 0",
        "412.53, 412.5",
        "412.25, 412.3",       // exact in binary, one digit too many: half up (TeaVM's round(MathContext) kept it)
        "1.0625, 1.063",
        "-1.0625, -1.063",
        "16.3333333, 16.33",
        "-0.16666666, -0.1667",
        "1234.56, 1234.6",
        "99999.4, 99999.4",
        "100000, 1.00e5",
        "0.001, 0.001",
        "123456.7, 1.23e5",
        "-987654321, -9.88e8",
        "0.000123, 1.23e-4",
        "0.001873, 0.001873",
        "Infinity, Infinity",
    })
    void decimalsStayShort(double v, String expected) {
        assertEquals(expected, ShortNumbers.decimal(v));
    }

    @ParameterizedTest
    @CsvSource({
        // the lecture's practice problems 3 and 4
        "-0.16666666666666666, -1/6",
        "0.6666666666666666, 2/3",
        "0.5625, 9/16",
        "-0.0625, -1/16",
        "0.5, 1/2",
        "1.5263157894736843, 29/19",
        "0.015625, 1/64",
        "-3.5, -7/2",
    })
    void smallFractionsAreFound(double v, String expected) {
        assertEquals(expected, ShortNumbers.fraction(v));
        assertEquals(expected, ShortNumbers.fractionOrDecimal(v));
    }

    @ParameterizedTest
    @CsvSource({
        "1, whole numbers are written as decimals",
        "0, zero too",
        "-2, and negative ones",
        "0.014925373134328358, 1/67: past sixty-fourths",
        "0.3137, no small denominator",
        "0.6666666667, 2/3 + 3e-11: more than round-off away",
    })
    void otherNumbersAreNoFraction(double v, String why) {
        assertEquals("", ShortNumbers.fraction(v), why);
        assertEquals(ShortNumbers.decimal(v), ShortNumbers.fractionOrDecimal(v), why);
    }

    @ParameterizedTest
    @CsvSource({
        // a few ulps off, as a product of differences divided once comes out
        "0.6666666666666667, 2/3",
        "0.6666666666666673, 2/3",
        "562.5000000000002, 1125/2",
    })
    void roundOffIsForgiven(double v, String expected) {
        assertEquals(expected, ShortNumbers.fraction(v));
    }
}
