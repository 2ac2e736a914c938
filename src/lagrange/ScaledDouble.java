package lagrange;

/**
 * A number kept as {@code mantissa * 2^exponent}, the mantissa a double that is 0 or of magnitude
 * in [1, 2), the exponent an int: the slow path of {@link ScaledTableau} and {@link LagrangeWeights},
 * taken only where a double would overflow or underflow on the way to a result that fits.
 *
 * <p>Each operation is one double operation on the mantissas followed by an exact rescaling by a
 * power of two, so it rounds exactly as the double operation would have, had that one neither
 * overflowed nor underflowed: where the doubles do fit, the answers agree bit for bit.
 */
record ScaledDouble(double mantissa, int exponent) {

    static final ScaledDouble ZERO = new ScaledDouble(0, 0);
    static final ScaledDouble ONE = new ScaledDouble(1, 0);

    /** Lifts a subnormal into the normal range before its exponent is read: 2^54 > 2^52. */
    private static final int SUBNORMAL_LIFT = 54;

    static ScaledDouble of(double x) {
        return normalized(x, 0);
    }

    /**
     * x - y for finite doubles, also where the double difference overflows: then it is taken of
     * the halves, exact for numbers that large, and the exponent raised by one.
     */
    static ScaledDouble difference(double x, double y) {
        double d = x - y;
        if (Double.isFinite(d)) {
            return of(d);
        }
        return normalized(x / 2 - y / 2, 1);
    }

    /** x * 2^exponent in normal form; x finite. */
    private static ScaledDouble normalized(double x, int exponent) {
        if (x == 0) {
            return ZERO;
        }
        int k = Math.getExponent(x);
        if (k < Double.MIN_EXPONENT) {
            x = Math.scalb(x, SUBNORMAL_LIFT);
            exponent -= SUBNORMAL_LIFT;
            k = Math.getExponent(x);
        }
        return new ScaledDouble(Math.scalb(x, -k), exponent + k);
    }

    ScaledDouble plus(ScaledDouble other) {
        if (mantissa == 0) {
            return other;
        }
        if (other.mantissa == 0) {
            return this;
        }
        // aligned on the larger exponent: the smaller term shrinks, and only bits far below the
        // sum's last place can fall off, so the one rounding is that of the double sum
        int e = Math.max(exponent, other.exponent);
        return normalized(Math.scalb(mantissa, exponent - e) + Math.scalb(other.mantissa, other.exponent - e), e);
    }

    ScaledDouble minus(ScaledDouble other) {
        return plus(new ScaledDouble(-other.mantissa, other.exponent));
    }

    ScaledDouble times(ScaledDouble other) {
        return normalized(mantissa * other.mantissa, exponent + other.exponent);
    }

    /** this / other; other is never 0 here (distinct nodes have a non-zero difference). */
    ScaledDouble over(ScaledDouble other) {
        return normalized(mantissa / other.mantissa, exponent - other.exponent);
    }

    /**
     * The nearest double: infinite when the number overflows the double range, subnormal or 0
     * when it underflows (within 2^-1074, the spacing of doubles there).
     */
    double toDouble() {
        return Math.scalb(mantissa, exponent);
    }
}
