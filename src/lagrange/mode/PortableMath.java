package lagrange.mode;

/**
 * The JVM's {@code Math.round}, {@code Math.rint} and {@code Math.ulp}, computed so that the
 * browser gives the same. TeaVM 0.16's class library rounds ties away from zero
 * ({@code Math.round(-2.5)} is -3, {@code Math.rint(2.5)} is 3), rounds 0.49999999999999994 to
 * 1, wraps a double beyond the range of long when it casts (1e20 becomes 7766279631452241920,
 * and its {@code rint} of an infinity or NaN throws), and its {@code Math.ulp(1)} is 1.9e-93.
 * Here only {@code floor}, comparisons, exact subtraction and the bits of a double are used,
 * which are the same on both.
 */
public final class PortableMath {

    /** The largest long as the nearest double, 2^63: at and above it a long is saturated. */
    private static final double TWO_TO_63 = 0x1p63;
    private static final int SIGNIFICAND_BITS = 52;
    private static final long EXPONENT_MASK = 0x7FF;

    private PortableMath() {
    }

    /**
     * The long nearest v, a tie going up (towards positive infinity), as the JVM's
     * {@code Math.round(double)}: round(2.5) is 3, round(-2.5) is -2, 0.49999999999999994 is 0,
     * NaN is 0, beyond the range of long the nearest end of it. O(1).
     */
    public static long round(double v) {
        // The JVM's cast gives 0 for NaN and saturates by itself, so on the JVM these two tests
        // change nothing (PIT's mutants of them survive); TeaVM's cast throws or wraps instead.
        if (Double.isNaN(v)) {
            return 0;
        }
        double below = Math.floor(v);
        // exact where it matters: v - floor(v) loses nothing for |v| >= 1 (Sterbenz's lemma) nor in (-1, -0.5)
        double whole = v - below >= 0.5 ? below + 1 : below;
        return whole >= TWO_TO_63 ? Long.MAX_VALUE : (long) Math.max(-TWO_TO_63, whole);
    }

    /**
     * The whole number nearest v, a tie going to the even one, as the JVM's {@code Math.rint}:
     * rint(2.5) is 2, rint(-2.5) is -2, rint(3.5) is 4, rint(-0.3) is -0.0; an infinity, NaN
     * and any v beyond 2^52 in size (all whole) are v itself. O(1).
     */
    public static double rint(double v) {
        double below = Math.floor(v);
        // NaN for an infinity or NaN, which then stays v (below)
        double fraction = v - below;
        boolean up = fraction > 0.5 || fraction == 0.5 && below % 2 != 0;
        double rounded = up ? below + 1 : below;
        // a zero keeps v's sign, as Math.rint(-0.3) is -0.0
        return rounded == 0 ? 0 * v : rounded;
    }

    /**
     * The distance from |v| to the next larger double, as the JVM's {@code Math.ulp}: 2^-52 for
     * 1, Double.MIN_VALUE for 0 and the subnormals, infinity for an infinity, NaN for NaN. O(1).
     */
    public static double ulp(double v) {
        long exponent = (Double.doubleToRawLongBits(v) >>> SIGNIFICAND_BITS) & EXPONENT_MASK;
        if (exponent == EXPONENT_MASK) {
            return Math.abs(v);
        }
        return exponent > SIGNIFICAND_BITS ? Double.longBitsToDouble((exponent - SIGNIFICAND_BITS) << SIGNIFICAND_BITS)
                : Double.longBitsToDouble(1L << Math.max(0, exponent - 1));
    }
}
