package lagrange.mode;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.math.BigDecimal;
import java.math.MathContext;
import java.math.RoundingMode;
import java.util.List;
import java.util.Locale;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import net.jqwik.api.Tuple;
import net.jqwik.api.Tuple.Tuple2;
import net.jqwik.api.constraints.IntRange;

/**
 * Decimals gives, for every double, the text the JVM's Formatter gives today, for every pattern
 * the program writes numbers with (%.0f to %.3f, %.2e, %.3g, %.4g) and their neighbours. The
 * numbers are drawn where the two could part: any bit pattern (tiny, huge, subnormal, NaN),
 * decimal ties at each place (x.5, x.25, x.125, 2.675), binary ties (k / 2^j), short decimals,
 * values just below a power of ten (9.995, 99.95, 9.9995e-5), all with either sign and zero.
 */
class DecimalsPropertiesTest {

    private static final int TRIES = 2000;

    @Property(tries = TRIES)
    void fixedIsTheFormattersF(@ForAll("numbers") double v, @ForAll @IntRange(min = 0, max = 6) int decimals) {
        assertEquals(String.format(Locale.ROOT, "%." + decimals + "f", v), Decimals.fixed(v, decimals),
                () -> "v = " + v);
    }

    @Property(tries = TRIES)
    void scientificIsTheFormattersE(@ForAll("numbers") double v, @ForAll @IntRange(min = 0, max = 6) int decimals) {
        assertEquals(String.format(Locale.ROOT, "%." + decimals + "e", v), Decimals.scientific(v, decimals),
                () -> "v = " + v);
    }

    @Property(tries = TRIES)
    void generalIsTheFormattersG(@ForAll("numbers") double v, @ForAll @IntRange(min = 0, max = 7) int significant) {
        assertEquals(String.format(Locale.ROOT, "%." + significant + "g", v), Decimals.general(v, significant),
                () -> "v = " + v);
    }

    /** The patterns the program writes, each over every kind of number at once. */
    @Property(tries = TRIES)
    void everyPatternTheProgramUses(@ForAll("numbers") double v) {
        assertEquals(String.format(Locale.ROOT, "%.0f|%.1f|%.2f|%.3f|%.2e|%.3g|%.4g", v, v, v, v, v, v, v),
                String.join("|", Decimals.fixed(v, 0), Decimals.fixed(v, 1), Decimals.fixed(v, 2), Decimals.fixed(v, 3),
                        Decimals.scientific(v, 2), Decimals.general(v, 3), Decimals.general(v, 4)),
                () -> "v = " + v);
    }

    /** The same number as the JVM's round(MathContext), whose TeaVM twin leaves a one-digit excess unrounded. */
    @Property(tries = TRIES)
    void significantIsTheJvmsRound(@ForAll("numbers") double v, @ForAll @IntRange(min = 1, max = 20) int count) {
        if (Double.isFinite(v)) {
            BigDecimal exact = new BigDecimal(v);
            BigDecimal shortest = new BigDecimal(Double.toString(v));
            assertEquals(0, exact.round(new MathContext(count, RoundingMode.HALF_UP))
                    .compareTo(Decimals.significant(exact, count)), () -> "v = " + v);
            assertEquals(0, shortest.round(new MathContext(count, RoundingMode.HALF_UP))
                    .compareTo(Decimals.significant(shortest, count)), () -> "v = " + v);
        }
    }

    @Provide
    static Arbitrary<Double> numbers() {
        Arbitrary<Double> signed = Arbitraries.frequencyOf(List.of(
                weighted(3, Arbitraries.longs().map(Double::longBitsToDouble)),
                weighted(3, decimalTies()),
                weighted(2, binaryTies()),
                weighted(2, shortDecimals()),
                weighted(2, belowPowersOfTen()),
                weighted(1, Arbitraries.of(0.0, Double.MIN_VALUE, Double.MIN_NORMAL, Double.MAX_VALUE,
                        Double.POSITIVE_INFINITY, Double.NaN, 0.49999999999999994, 0x1p52 + 1, 0x1p63))));
        return Arbitraries.frequencyOf(List.of(weighted(1, signed.map(v -> -v)), weighted(1, signed)));
    }

    /** An odd number of fives at the first place dropped: 0.5, 2.25, 0.125 scaled, 2.675. */
    private static Arbitrary<Double> decimalTies() {
        return Arbitraries.integers().between(0, 999_999).flatMap(k -> Arbitraries.integers().between(-12, 12)
                .map(scale -> BigDecimal.valueOf(10L * k + 5).scaleByPowerOfTen(-scale - 1).doubleValue()));
    }

    /** k / 2^j, exact in binary: 0.5, 0.25, 0.125, 2.5, 1.375. */
    private static Arbitrary<Double> binaryTies() {
        return Arbitraries.integers().between(0, 1_000_000).flatMap(k -> Arbitraries.integers().between(0, 30)
                .map(j -> Math.scalb((double) k, -j)));
    }

    /** Up to seven digits at any scale from 10^-330 to 10^310. */
    private static Arbitrary<Double> shortDecimals() {
        return Arbitraries.longs().between(0, 9_999_999).flatMap(unscaled -> Arbitraries.integers().between(-310, 330)
                .map(scale -> BigDecimal.valueOf(unscaled, scale).doubleValue()));
    }

    /** 10^e (1 - d 10^-p): nines that carry into the next power when rounded (9.995, 99.95). */
    private static Arbitrary<Double> belowPowersOfTen() {
        return Arbitraries.integers().between(1, 8).flatMap(p -> Arbitraries.integers().between(-8, 8)
                .flatMap(e -> Arbitraries.integers().between(1, 9).map(d -> BigDecimal.ONE
                        .subtract(BigDecimal.valueOf(d, p)).scaleByPowerOfTen(e).doubleValue())));
    }

    private static Tuple2<Integer, Arbitrary<Double>> weighted(int weight, Arbitrary<Double> numbers) {
        return Tuple.of(weight, numbers);
    }
}
