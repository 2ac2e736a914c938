package lagrange;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.DoubleRange;
import net.jqwik.api.constraints.IntRange;
import net.jqwik.api.constraints.Size;
import net.jqwik.api.constraints.UniqueElements;

/**
 * Scaling by a power of two is exact in binary floating point, and the polynomial scales with its
 * values and is unchanged by scaling its parameter axis. So the doubles' answer for moderate
 * numbers fixes, bit for bit, the answer for the same numbers scaled towards either end of the
 * double range, where the doubles on the way overflow and the scaled tableau answers; and where
 * the scaled answer is beyond the range, the exception says so.
 */
class NevilleScalingPropertiesTest {

    /** Nodes k 2^e, integers k in [-20, 20]; t = u 2^e, |u| <= 30: below 2^1024 for e <= 1019. */
    @Property
    void scalingTheNodesAndTChangesNoBit(
            @ForAll @Size(min = 1, max = 8) @UniqueElements List<@IntRange(min = -20, max = 20) Integer> ks,
            @ForAll @Size(8) List<@DoubleRange(min = -1000, max = 1000) Double> values,
            @ForAll @DoubleRange(min = -30, max = 30) double u,
            @ForAll @IntRange(min = -900, max = 1019) int e) {
        double[] ks1 = ks.stream().mapToDouble(Integer::doubleValue).toArray();
        double[] ps = values.stream().limit(ks1.length).mapToDouble(Double::doubleValue).toArray();
        double expected = Neville.iterative(ks1, ps, u);
        double[] ts = new double[ks1.length];
        for (int i = 0; i < ts.length; i++) {
            ts[i] = Math.scalb(ks1[i], e);
        }
        double t = Math.scalb(u, e);
        assertEquals(expected, Neville.iterative(ts, ps, t), 0);
        assertEquals(expected, Neville.recursive(ts, ps, t), 0);
        assertEquals(expected, Neville.tableau(ts, ps, t)[ts.length - 1][0], 0);
    }

    /** Values below 1000 < 2^10 scaled by 2^f: finite input for f <= 1013. */
    @Property
    void scalingTheValuesScalesEveryEntryExactlyOrSaysItOverflows(
            @ForAll @Size(min = 1, max = 8) @UniqueElements List<@IntRange(min = -20, max = 20) Integer> ks,
            @ForAll @Size(8) List<@DoubleRange(min = -1000, max = 1000) Double> values,
            @ForAll @DoubleRange(min = -30, max = 30) double t,
            @ForAll @IntRange(min = -900, max = 1013) int f) {
        double[] ts = ks.stream().mapToDouble(Integer::doubleValue).toArray();
        double[] ps = values.stream().limit(ts.length).mapToDouble(Double::doubleValue).toArray();
        double[][] unscaled = Neville.tableau(ts, ps, t);
        double[] scaledPs = new double[ps.length];
        for (int i = 0; i < ps.length; i++) {
            scaledPs[i] = Math.scalb(ps[i], f);
        }
        double apex = Math.scalb(unscaled[ts.length - 1][0], f);
        if (Double.isFinite(apex)) {
            assertEquals(apex, Neville.iterative(ts, scaledPs, t), 0);
            assertEquals(apex, Neville.recursive(ts, scaledPs, t), 0);
        } else {
            assertOverflows(() -> Neville.iterative(ts, scaledPs, t));
            assertOverflows(() -> Neville.recursive(ts, scaledPs, t));
        }
        boolean everyEntryFits = true;
        for (double[] row : unscaled) {
            for (double entry : row) {
                everyEntryFits &= Double.isFinite(Math.scalb(entry, f));
            }
        }
        if (everyEntryFits) {
            double[][] scaled = Neville.tableau(ts, scaledPs, t);
            for (int j = 0; j < ts.length; j++) {
                for (int i = 0; i + j < ts.length; i++) {
                    assertEquals(Math.scalb(unscaled[j][i], f), scaled[j][i], 0, "tableau[" + j + "][" + i + "]");
                }
            }
        } else {
            assertOverflows(() -> Neville.tableau(ts, scaledPs, t));
        }
    }

    private static void assertOverflows(Runnable call) {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, call::run);
        assertTrue(e.getMessage().contains("overflows the double range"), e.getMessage());
    }
}
