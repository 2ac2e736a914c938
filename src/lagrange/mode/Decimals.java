package lagrange.mode;

import java.math.BigDecimal;
import java.math.RoundingMode;

/**
 * Numbers as text, the same on every surface: the texts the JVM's
 * {@code String.format(Locale.ROOT, "%.Nf" / "%.Ne" / "%.Ng", v)} gives, computed by
 * {@link BigDecimal} alone. The browser's class library (TeaVM 0.16) has no {@code %e} or
 * {@code %g} and rounds {@code %.Nf} ties its own way; {@code Double.toString} and the parts of
 * {@code BigDecimal} used here behave the same on both. ({@link PortableMath#round} is the
 * JVM's {@code Math.round}, for a whole number shown.)
 *
 * <p>Like the JVM's {@code Formatter}, each routine rounds half up from the digits
 * {@code Double.toString} writes (the shortest that read back to v), not from v's exact binary
 * value: 0.125 is "0.13" and 2.675, whose double lies below 2.675, is "2.68". A negative number,
 * and -0.0, keep their sign when rounded to zero ("-0.00"); NaN and the infinities are written
 * "NaN", "Infinity", "-Infinity". Cost: O(d) for d digits written.
 *
 * <p>Only {@code setScale}, {@code movePointLeft} and {@code unscaledValue} of BigDecimal are
 * used: TeaVM's {@code round(MathContext)} leaves a number unrounded when it has one digit too
 * many (1.005 to three digits stays 1.005), and its {@code precision()} is not needed.
 */
public final class Decimals {

    private static final int LEAST_EXPONENT_DIGITS = 2;

    private Decimals() {
    }

    /**
     * v with exactly {@code decimals} digits after the point, as {@code "%.{decimals}f"}:
     * fixed(2.5, 0) is "3", fixed(0.25, 1) is "0.3", fixed(-0.001, 2) is "-0.00".
     *
     * @throws IllegalArgumentException if decimals is negative
     */
    public static String fixed(double v, int decimals) {
        requireCount(decimals, "decimals");
        if (!Double.isFinite(v)) {
            return special(v);
        }
        return sign(v) + digits(v).setScale(decimals, RoundingMode.HALF_UP).toPlainString();
    }

    /**
     * v as d.ddd e±xx with {@code decimals} digits after the point and an exponent of at least
     * two digits, as {@code "%.{decimals}e"}: scientific(12345, 2) is "1.23e+04",
     * scientific(0, 2) is "0.00e+00", scientific(1e-300, 1) is "1.0e-300".
     *
     * @throws IllegalArgumentException if decimals is negative
     */
    public static String scientific(double v, int decimals) {
        requireCount(decimals, "decimals");
        if (!Double.isFinite(v)) {
            return special(v);
        }
        BigDecimal rounded = significant(digits(v), decimals + 1);
        int exponent = exponent(rounded);
        BigDecimal mantissa = rounded.movePointLeft(exponent).setScale(decimals, RoundingMode.UNNECESSARY);
        String power = Integer.toString(Math.abs(exponent));
        return sign(v) + mantissa.toPlainString() + (exponent < 0 ? "e-" : "e+")
                + "0".repeat(Math.max(0, LEAST_EXPONENT_DIGITS - power.length())) + power;
    }

    /**
     * v to {@code significant} significant digits (0 counts as 1), as {@code "%.{significant}g"}:
     * in fixed notation when the rounded value is from 10^-4 up to below 10^significant, else in
     * scientific: general(0.0150, 3) is "0.0150", general(99.96, 3) is "100", general(1234.5, 3)
     * is "1.23e+03", general(0, 4) is "0.000".
     *
     * @throws IllegalArgumentException if significant is negative
     */
    public static String general(double v, int significant) {
        requireCount(significant, "significant");
        if (!Double.isFinite(v)) {
            return special(v);
        }
        int kept = Math.max(1, significant);
        BigDecimal rounded = significant(digits(v), kept);
        int exponent = exponent(rounded);
        if (exponent < -4 || exponent >= kept) {
            return scientific(v, kept - 1);
        }
        return sign(v) + rounded.setScale(kept - 1 - exponent, RoundingMode.UNNECESSARY).toPlainString();
    }

    /** |v|'s shortest decimal digits, as Double.toString writes them; v is finite. */
    private static BigDecimal digits(double v) {
        return new BigDecimal(Double.toString(Math.abs(v)));
    }

    /**
     * value rounded half up to {@code count} significant digits, as {@code round(new
     * MathContext(count))} on the JVM, but with the scale of the last digit kept: a carry gives
     * one digit more, 9.995 to three digits is 10.00 (the same number as the JVM's 10.0); zero
     * stays as it is.
     *
     * @throws IllegalArgumentException if count is below 1
     */
    public static BigDecimal significant(BigDecimal value, int count) {
        if (count < 1) {
            throw new IllegalArgumentException("count is " + count + ": at least one significant digit is kept");
        }
        return value.signum() == 0 ? value : value.setScale(count - 1 - exponent(value), RoundingMode.HALF_UP);
    }

    /** The power of ten of the leading digit: 2 for 123, -3 for 0.00123, 1 for 10.00; 0 for zero. */
    private static int exponent(BigDecimal value) {
        return value.signum() == 0 ? 0 : value.unscaledValue().abs().toString().length() - value.scale() - 1;
    }

    /** "-" for a negative number or -0.0, as the Formatter writes them, else "". */
    private static String sign(double v) {
        return Double.compare(v, 0.0) < 0 ? "-" : "";
    }

    private static String special(double v) {
        return Double.isNaN(v) ? "NaN" : sign(v) + "Infinity";
    }

    private static void requireCount(int count, String name) {
        if (count < 0) {
            throw new IllegalArgumentException(name + " is " + count + ": a count of digits is at least 0");
        }
    }
}
