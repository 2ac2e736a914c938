package lagrange;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import lagrange.Subdivision.Parametrization;
import lagrange.SubdivisionFixtures.Scheme;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Assume;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import net.jqwik.api.constraints.DoubleRange;
import net.jqwik.api.constraints.IntRange;

/** Invariants of every scheme on random clicked polylines in the plane. */
class SubdivisionSchemesPropertiesTest {

    /**
     * Round-off of double relative to the size of the coordinates: some hundred operations of
     * 1.1e-16, amplified by at most 1.5 (the sum of the weights' magnitudes) per round.
     */
    private static final double ROUND_OFF = 1e-12;

    /** The small integers of hugeCoordinates times 2^HUGE reach 2^1023, near Double.MAX_VALUE. */
    private static final int HUGE = 1020;

    @Property
    void everySchemeKeepsItsPointsAndCountsRight(@ForAll("clicks") double[][] points,
            @ForAll Scheme scheme,
            @ForAll @IntRange(min = 0, max = Subdivision.MAX_LEVELS) int levels) {
        double[][] refined = scheme.refine(points, levels);
        assertEquals((points.length - 1) * (1 << levels) + 1, refined.length);
        for (int i = 0; i < points.length; i++) {
            if (scheme.interpolates() || i == 0 || i == points.length - 1) {
                assertArrayEquals(points[i], refined[i << levels], 0, "point " + i);
            }
        }
        for (double[] point : refined) {
            assertTrue(Double.isFinite(point[0]) && Double.isFinite(point[1]));
        }
    }

    /**
     * UNIFORM and J_s use no lengths, only affine combinations: they commute with every affine
     * map, a shear as well as a rotation (CHORDAL and CENTRIPETAL only with similarities).
     */
    @Property
    void uniformAndJSplinesCommuteWithAffineMaps(@ForAll("clicks") double[][] points,
            @ForAll @DoubleRange(min = -0.5, max = 2.5) double s,
            @ForAll @IntRange(min = 0, max = 5) int levels,
            @ForAll @DoubleRange(min = -2, max = 2) double a,
            @ForAll @DoubleRange(min = -2, max = 2) double b,
            @ForAll @DoubleRange(min = -2, max = 2) double c,
            @ForAll @DoubleRange(min = -2, max = 2) double d,
            @ForAll @DoubleRange(min = -1000, max = 1000) double shift) {
        // a nearly singular map could send two clicks to one place, and they would be merged
        Assume.that(Math.abs(a * d - b * c) > 0.1);
        double[] map = {a, b, c, d, shift};
        double[][] moved = new double[points.length][];
        for (int i = 0; i < points.length; i++) {
            moved[i] = apply(map, points[i]);
        }
        // the moved points are at most 4 * 600 + 1000 from the origin, and so (nearly) the curve
        double size = 4 * 600 + 1000;
        double[][][] refined = {
            Subdivision.refine(points, levels, Parametrization.UNIFORM),
            Subdivision.jSpline(points, levels, s)};
        double[][][] refinedMoved = {
            Subdivision.refine(moved, levels, Parametrization.UNIFORM),
            Subdivision.jSpline(moved, levels, s)};
        for (int scheme = 0; scheme < refined.length; scheme++) {
            for (int k = 0; k < refined[scheme].length; k++) {
                assertArrayEquals(apply(map, refined[scheme][k]), refinedMoved[scheme][k],
                        ROUND_OFF * size, "scheme " + scheme + ", point " + k);
            }
        }
    }

    /** J_0 is refine(UNIFORM): exactly on pixels (see JSplineTest), to round-off on any points. */
    @Property
    void jZeroIsUniform(@ForAll("clicks") double[][] points,
            @ForAll @IntRange(min = 0, max = Subdivision.MAX_LEVELS) int levels,
            @ForAll @DoubleRange(min = -1, max = 1) double wobble) {
        assertArrayEquals(Subdivision.refine(points, levels, Parametrization.UNIFORM),
                Subdivision.jSpline(points, levels, 0));
        double[][] off = new double[points.length][];
        for (int i = 0; i < points.length; i++) {
            off[i] = new double[] {
                points[i][0] + wobble * Math.sin(i), points[i][1] + wobble / (i + 3)};
        }
        double[][] uniform = Subdivision.refine(off, levels, Parametrization.UNIFORM);
        double[][] jZero = Subdivision.jSpline(off, levels, 0);
        for (int k = 0; k < uniform.length; k++) {
            assertArrayEquals(uniform[k], jZero[k], ROUND_OFF * 600);
        }
    }

    /**
     * Coordinates up to 2^1023: the curve of the small integers scaled up, to the bit (scaling by
     * a power of two is exact), or an IllegalArgumentException exactly where that overflows.
     */
    @Property
    void hugeCoordinatesGiveTheScaledCurveOrAnException(@ForAll("hugeClicks") double[][] small,
            @ForAll Scheme scheme, @ForAll @IntRange(min = 0, max = 4) int levels) {
        double[][] huge = new double[small.length][];
        for (int i = 0; i < small.length; i++) {
            huge[i] = new double[] {Math.scalb(small[i][0], HUGE), Math.scalb(small[i][1], HUGE)};
        }
        double[][] expected = scheme.refine(small, levels);
        boolean overflows = false;
        for (double[] point : expected) {
            for (int d = 0; d < point.length; d++) {
                point[d] = Math.scalb(point[d], HUGE);
                overflows |= Double.isInfinite(point[d]);
            }
        }
        if (overflows) {
            assertThrows(IllegalArgumentException.class, () -> scheme.refine(huge, levels));
        } else {
            assertArrayEquals(expected, scheme.refine(huge, levels));
        }
    }

    /** 2 to 12 distinct pixels in [0, 600]^2 in a row: what a user clicks, once merged. */
    @Provide
    Arbitrary<double[][]> clicks() {
        return distinctInARow(Arbitraries.integers().between(0, 600));
    }

    /** 2 to 12 points of integers in [-8, 8]: times 2^1020, up to 2^1023. */
    @Provide
    Arbitrary<double[][]> hugeClicks() {
        return distinctInARow(Arbitraries.integers().between(-8, 8));
    }

    private static Arbitrary<double[][]> distinctInARow(Arbitrary<Integer> coordinate) {
        Arbitrary<double[]> point = coordinate.list().ofSize(2)
                .map(xy -> new double[] {xy.get(0), xy.get(1)});
        return point.list().ofMinSize(2).ofMaxSize(12)
                .filter(list -> {
                    for (int i = 1; i < list.size(); i++) {
                        if (java.util.Arrays.equals(list.get(i), list.get(i - 1))) {
                            return false;
                        }
                    }
                    return true;
                })
                .map(list -> list.toArray(new double[0][]));
    }

    /** (a x + b y + shift, c x + d y + shift). */
    private static double[] apply(double[] map, double[] p) {
        return new double[] {map[0] * p[0] + map[1] * p[1] + map[4],
            map[2] * p[0] + map[3] * p[1] + map[4]};
    }
}
