package lagrange.mode;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/** PortableMath at the values where TeaVM's class library parts from the JVM's Math. */
class PortableMathTest {

    @ParameterizedTest
    @CsvSource({
        "2.5, 3",
        "-2.5, -2",             // TeaVM: -3
        "-0.5, 0",
        "0.49999999999999994, 0",  // TeaVM: 1
        "-0.49999999999999994, 0",
        "-1.5000000000000002, -2",
        "4503599627370497, 4503599627370497",  // 2^52 + 1, TeaVM: 2^52 + 2
        "-7.25, -7",
        "NaN, 0",
        "1e20, 9223372036854775807",           // TeaVM wraps: 7766279631452241920
        "9.223372036854775807e18, 9223372036854775807",
        "-9.223372036854775808e18, -9223372036854775808",
        "-1e300, -9223372036854775808",
        "Infinity, 9223372036854775807",
        "-Infinity, -9223372036854775808",
    })
    void roundIsMathRoundOnTheJvm(double v, long rounded) {
        assertEquals(rounded, PortableMath.round(v));
    }

    @ParameterizedTest
    @CsvSource({
        "2.5, 2.0",             // TeaVM: 3
        "-2.5, -2.0",
        "3.5, 4.0",
        "-0.3, -0.0",
        "-0.5, -0.0",
        "0.5, 0.0",
        "-0.0, -0.0",
        "0.49999999999999994, 0.0",
        "4503599627370497, 4503599627370497",
        "1e20, 1e20",           // TeaVM: 7.766279631452242E18
        "Infinity, Infinity",   // TeaVM throws
        "NaN, NaN",
        "-1.5, -2.0",
        "7.25, 7.0",
    })
    void rintIsMathRintOnTheJvm(double v, double rounded) {
        assertEquals(Double.doubleToLongBits(rounded), Double.doubleToLongBits(PortableMath.rint(v)));
    }

    @ParameterizedTest
    @CsvSource({
        "1, 2.220446049250313E-16",   // TeaVM: 1.9176146348819244E-93
        "-2.5, 4.440892098500626E-16", // TeaVM: 4.9E-324
        "0, 4.9E-324",
        "-0.0, 4.9E-324",
        "4.9E-324, 4.9E-324",
        "2.2250738585072014E-308, 4.9E-324",
        "4.450147717014403E-308, 9.9E-324",
        "1e300, 1.487016908477783E284",
        "0x1p-971, 0x1p-1023",        // the largest exponent whose ulp is subnormal
        "0x1p-970, 0x1p-1022",
        "1.7976931348623157E308, 1.9958403095347198E292",
        "-Infinity, Infinity",
        "NaN, NaN",
    })
    void ulpIsMathUlpOnTheJvm(double v, double ulp) {
        assertEquals(Double.doubleToLongBits(ulp), Double.doubleToLongBits(PortableMath.ulp(v)));
    }
}
