package lagrange.mode;

import static org.junit.jupiter.api.Assertions.assertEquals;

import net.jqwik.api.Arbitrary;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;

/**
 * PortableMath against the JVM's Math, bit for bit, over the numbers DecimalsPropertiesTest
 * draws (any bit pattern, ties, short decimals, nines, with either sign) and a seventh of each.
 */
class PortableMathPropertiesTest {

    @Property(tries = 3000)
    void roundIsTheJvmsMathRound(@ForAll("numbers") double v) {
        assertEquals(Math.round(v), PortableMath.round(v), () -> "v = " + v);
        assertEquals(Math.round(v / 7), PortableMath.round(v / 7), () -> "v / 7, v = " + v);
    }

    @Property(tries = 3000)
    void rintIsTheJvmsMathRint(@ForAll("numbers") double v) {
        assertEquals(Double.doubleToLongBits(Math.rint(v)), Double.doubleToLongBits(PortableMath.rint(v)),
                () -> "v = " + v);
        assertEquals(Double.doubleToLongBits(Math.rint(v / 7)), Double.doubleToLongBits(PortableMath.rint(v / 7)),
                () -> "v / 7, v = " + v);
    }

    @Property(tries = 3000)
    void ulpIsTheJvmsMathUlp(@ForAll("numbers") double v) {
        assertEquals(Double.doubleToLongBits(Math.ulp(v)), Double.doubleToLongBits(PortableMath.ulp(v)),
                () -> "v = " + v);
    }

    @Provide
    Arbitrary<Double> numbers() {
        return DecimalsPropertiesTest.numbers();
    }
}
