package lagrange.mode;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.math.BigDecimal;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/**
 * The texts the program shows, and the cases where the browser's class library parts from the
 * JVM's: ties, negative ties, -0.0, the exponent's width, the switch of %g between notations.
 */
class DecimalsTest {

    @ParameterizedTest
    @CsvSource({
        "2.5, 0, 3",           // TeaVM's %.0f writes 2
        "0.5, 0, 1",           // and 0
        "-2.5, 0, -3",         // half up is away from zero, as the Formatter rounds
        "0.25, 1, 0.3",        // TeaVM's %.1f writes 0.2
        "0.125, 2, 0.13",
        "2.675, 2, 2.68",      // the double lies below 2.675: rounded from its digits, not its bits
        "1.005, 2, 1.01",
        "9.995, 2, 10.00",
        "-0.001, 2, -0.00",    // the sign stays
        "-0.0, 1, -0.0",
        "0, 3, 0.000",
        "1.23456, 3, 1.235",
        "1e20, 0, 100000000000000000000",
        "4.9e-324, 2, 0.00",
        "1.5, 1, 1.5",         // the timeline's end, 1.5 s
        "0.3333333333333333, 3, 0.333",
    })
    void fixedWritesTheFormattersF(double v, int decimals, String text) {
        assertEquals(text, Decimals.fixed(v, decimals));
    }

    @ParameterizedTest
    @CsvSource({
        "12345, 2, 1.23e+04",
        "2.4913e-7, 2, 2.49e-07",
        "310000, 2, 3.10e+05",
        "0, 2, 0.00e+00",
        "-0.0, 2, -0.00e+00",
        "9.995, 2, 1.00e+01",  // the carry raises the exponent
        "1.5, 0, 2e+00",
        "-1.5, 1, -1.5e+00",
        "1e-300, 1, 1.0e-300",
        "1.7976931348623157e308, 2, 1.80e+308",
        "123456789, 6, 1.234568e+08",
    })
    void scientificWritesTheFormattersE(double v, int decimals, String text) {
        assertEquals(text, Decimals.scientific(v, decimals));
    }

    @ParameterizedTest
    @CsvSource({
        "1.9234, 3, 1.92",      // README: max error 1.92
        "29.94, 3, 29.9",       // Lebesgue 29.9
        "0.10926, 3, 0.109",
        "2.4887, 3, 2.49",
        "0.015, 3, 0.0150",     // fixed notation keeps the significant zero
        "99.96, 3, 100",        // rounded to 100, still below 10^3: fixed, no decimals
        "999.5, 3, 1.00e+03",   // rounded to 10^3: scientific
        "1e-4, 3, 0.000100",    // 10^-4 is the smallest in fixed notation
        "9.9999e-5, 3, 0.000100",
        "9.9e-5, 3, 9.90e-05",
        "0.1376, 4, 0.1376",    // a weight as the lesson shows it
        "-0.0625, 4, -0.06250",
        "0, 4, 0.000",
        "-0.0, 4, -0.000",
        "2.5, 1, 3",
        "2.5, 0, 3",            // 0 significant digits count as 1
        "-1234567, 2, -1.2e+06",
    })
    void generalWritesTheFormattersG(double v, int significant, String text) {
        assertEquals(text, Decimals.general(v, significant));
    }

    @Test
    void nanAndTheInfinitiesAreWrittenAsJavaWritesThem() {
        for (int digits = 0; digits < 3; digits++) {
            assertEquals("NaN", Decimals.fixed(Double.NaN, digits));
            assertEquals("Infinity", Decimals.scientific(Double.POSITIVE_INFINITY, digits));
            assertEquals("-Infinity", Decimals.general(Double.NEGATIVE_INFINITY, digits));
        }
    }

    @ParameterizedTest
    @CsvSource({
        "1.005, 3, 1.01",       // TeaVM's round(new MathContext(3)) leaves 1.005
        "9.995, 3, 10.00",      // a carry keeps the last digit's place
        "12345, 4, 1.235E+4",
        "0.015, 1, 0.02",
        "-2.5, 1, -3",
        "0.0, 3, 0.0",
        "412.25, 4, 412.3",
    })
    void significantRoundsHalfUpToTheCount(String value, int count, String rounded) {
        assertEquals(rounded, Decimals.significant(new BigDecimal(value), count).toString());
    }

    @Test
    void aNegativeCountOfDigitsIsRefused() {
        assertEquals("count is 0: at least one significant digit is kept",
                assertThrows(IllegalArgumentException.class, () -> Decimals.significant(BigDecimal.ONE, 0))
                        .getMessage());
        assertEquals("decimals is -1: a count of digits is at least 0",
                assertThrows(IllegalArgumentException.class, () -> Decimals.fixed(1, -1)).getMessage());
        assertThrows(IllegalArgumentException.class, () -> Decimals.scientific(1, -1));
        assertEquals("significant is -2: a count of digits is at least 0",
                assertThrows(IllegalArgumentException.class, () -> Decimals.general(1, -2)).getMessage());
    }
}
