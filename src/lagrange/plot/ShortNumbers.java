package lagrange.plot;

import java.math.BigDecimal;
import lagrange.mode.Decimals;
import lagrange.mode.PortableMath;

/**
 * Numbers written short enough for the pyramid's cells, ten to a row in a 600-pixel window, and
 * the small fractions the lecture's practice problems answer with (-1/6, 2/3, 9/16, -1/16),
 * which a decimal would hide.
 */
public final class ShortNumbers {

    /** Fractions up to sixty-fourths count as small: the lecture's have denominators 6 and 16. */
    static final int LARGEST_DENOMINATOR = 64;
    /**
     * A value within this relative distance of p/q is p/q to round-off: the weights and blends
     * of pixel nodes are a few correctly rounded operations, each off by at most 2^-53.
     */
    static final double ROUND_OFF = 1e-12;
    /** Significant digits kept of a number below 1000 in size (pixels keep one decimal above). */
    private static final int DIGITS = 4;
    /** Beyond these sizes a decimal gets too long or too many zeros: written as 1.23e9. */
    private static final double LARGE = 1e5;
    private static final double SMALL = 1e-3;

    private ShortNumbers() {
    }

    /**
     * v in at most about seven characters: a whole number as it is ("300"), else 4 significant
     * digits or one decimal ("16.33", "-0.1667", "412.5"), very large or small ones as "1.23e9".
     */
    public static String decimal(double v) {
        double size = Math.abs(v);
        if (!Double.isFinite(v)) {
            return Double.toString(v);
        }
        if (v == PortableMath.rint(v) && size < LARGE) {
            return Long.toString((long) v);
        }
        if (size >= LARGE || size < SMALL) {
            String[] parts = Decimals.scientific(v, 2).split("e");
            return parts[0] + "e" + Integer.parseInt(parts[1]);
        }
        int wholeDigits = (int) Math.floor(Math.log10(size)) + 1;
        int kept = Math.max(DIGITS, wholeDigits + 1);
        return Decimals.significant(new BigDecimal(v), kept).stripTrailingZeros().toPlainString();
    }

    /** v as a fraction p/q in lowest terms with 1 < q <= 64, if it is one to round-off; else "". */
    public static String fraction(double v) {
        for (int q = 2; q <= LARGEST_DENOMINATOR; q++) {
            long p = PortableMath.round(v * q);
            if (Math.abs(v - (double) p / q) <= ROUND_OFF * Math.max(1, Math.abs(v)) && gcd(Math.abs(p), q) == 1) {
                return p + "/" + q;
            }
        }
        return "";
    }

    /** The fraction if v is one, else its decimal: "1/2", "0.3137". */
    public static String fractionOrDecimal(double v) {
        String fraction = fraction(v);
        return fraction.isEmpty() ? decimal(v) : fraction;
    }

    private static long gcd(long a, long b) {
        return b == 0 ? a : gcd(b, a % b);
    }
}
