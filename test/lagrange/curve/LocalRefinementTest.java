package lagrange.curve;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.function.UnaryOperator;
import lagrange.Subdivision;
import lagrange.Subdivision.Parametrization;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Assume;
import net.jqwik.api.Example;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import net.jqwik.api.constraints.IntRange;

/**
 * The part of a curve refined again after a drag is, to the bit, what refining all the points
 * again gives: for every scheme of the curve mode, every level, any point moved anywhere.
 */
class LocalRefinementTest {

    /** Scheme 0 to 2: the lecture's with uniform, chordal, centripetal t; 3 to 19: J_s, s = -1 to 3 by quarters. */
    private static final int SCHEMES = 20;

    private static UnaryOperator<double[][]> scheme(int code, int levels) {
        if (code < 3) {
            Parametrization parametrization = Parametrization.values()[code];
            return points -> Subdivision.refine(points, levels, parametrization);
        }
        double s = -1 + 0.25 * (code - 3);
        return points -> Subdivision.jSpline(points, levels, s);
    }

    /** 2 to 16 points in the window, with two decimals, as a drag or an opened file may place them. */
    @Provide
    Arbitrary<List<double[]>> clicks() {
        Arbitrary<Double> coordinate = Arbitraries.doubles().between(0, 600).ofScale(2);
        return coordinate.list().ofSize(2).map(xy -> new double[] {xy.get(0), xy.get(1)}).list().ofMinSize(2).ofMaxSize(16);
    }

    @Provide
    Arbitrary<double[]> places() {
        return Arbitraries.doubles().between(0, 600).ofScale(2).list().ofSize(2).map(xy -> new double[] {xy.get(0), xy.get(1)});
    }

    @Property(tries = 2000)
    void thePartRefinedAgainMakesTheWholeRefinement(@ForAll("clicks") List<double[]> points,
            @ForAll @IntRange(max = 15) int pick, @ForAll("places") double[] place,
            @ForAll @IntRange(max = 6) int levels, @ForAll @IntRange(max = SCHEMES - 1) int code) {
        Assume.that(noRepeats(points));
        UnaryOperator<double[][]> refine = scheme(code, levels);
        double[][] curve = refine.apply(points.toArray(double[][]::new));
        int moved = pick % points.size();
        List<double[]> after = new ArrayList<>(points);
        after.set(moved, place);
        Assume.that(noRepeats(after));

        assertTrue(LocalRefinement.update(curve, after, moved, levels, refine));
        assertRefinementOf(after, refine, curve);
    }

    @Example
    void thirtyZigzagPointsAtTheHighestLevelAsTheBenchmarkDragsThem() {
        List<double[]> points = zigzag(30);
        for (int code = 0; code < SCHEMES; code++) {
            UnaryOperator<double[][]> refine = scheme(code, Subdivision.MAX_LEVELS);
            double[][] curve = refine.apply(points.toArray(double[][]::new));
            for (int moved : new int[] {0, 1, 4, 5, 15, 24, 25, 28, 29}) {
                points.get(moved)[1] += 37;
                assertTrue(LocalRefinement.update(curve, points, moved, Subdivision.MAX_LEVELS, refine));
                assertRefinementOf(points, refine, curve);
            }
        }
    }

    @Example
    void aPointMovedOntoItsNeighbourIsLeftToAWholeRefinement() {
        List<double[]> points = zigzag(8);
        UnaryOperator<double[][]> refine = scheme(1, 3);
        double[][] curve = refine.apply(points.toArray(double[][]::new));
        double[][] before = curve.clone();
        points.set(4, points.get(5).clone());
        assertFalse(LocalRefinement.update(curve, points, 4, 3, refine), "the two merge: the curve gets shorter");
        for (int k = 0; k < curve.length; k++) {
            assertSame(before[k], curve[k], "nothing changed at " + k);
        }
        points.set(4, points.get(3).clone());
        assertFalse(LocalRefinement.update(curve, points, 4, 3, refine), "onto the one before");
    }

    @Example
    void aCurveOfAnotherLengthIsLeftToAWholeRefinement() {
        List<double[]> points = zigzag(8);
        UnaryOperator<double[][]> refine = scheme(1, 3);
        double[][] merged = refine.apply(zigzag(7).toArray(double[][]::new));
        assertFalse(LocalRefinement.update(merged, points, 4, 3, refine), "refined from fewer points");
        assertFalse(LocalRefinement.update(new double[1][], zigzag(1), 0, 3, refine), "one point has no curve to mend");
    }

    @Example
    void itRefinesOnlyTheTenEdgesAroundThePoint() {
        List<double[]> points = zigzag(30);
        int[] made = {0};
        UnaryOperator<double[][]> counted = part -> {
            made[0] += part.length;
            return Subdivision.refine(part, 2);
        };
        double[][] curve = Subdivision.refine(points.toArray(double[][]::new), 2);
        points.get(15)[0] += 3;
        LocalRefinement.update(curve, points, 15, 2, counted);
        assertEquals(2 * (LocalRefinement.REACH + LocalRefinement.MARGIN) + 1, made[0], "points 10 to 20");
        made[0] = 0;
        points.get(1)[0] += 3;
        LocalRefinement.update(curve, points, 1, 2, counted);
        assertEquals(1 + LocalRefinement.REACH + LocalRefinement.MARGIN + 1, made[0], "points 0 to 6, at the start");
    }

    private static void assertRefinementOf(List<double[]> points, UnaryOperator<double[][]> refine, double[][] curve) {
        double[][] whole = refine.apply(points.toArray(double[][]::new));
        assertEquals(whole.length, curve.length);
        for (int k = 0; k < whole.length; k++) {
            assertArrayEquals(whole[k], curve[k], "curve point " + k); // exactly: no tolerance
        }
    }

    private static boolean noRepeats(List<double[]> points) {
        for (int i = 1; i < points.size(); i++) {
            if (points.get(i)[0] == points.get(i - 1)[0] && points.get(i)[1] == points.get(i - 1)[1]) {
                return false;
            }
        }
        return true;
    }

    private static List<double[]> zigzag(int m) {
        List<double[]> points = new ArrayList<>();
        for (int i = 0; i < m; i++) {
            points.add(new double[] {20 + 560.0 * i / Math.max(1, m - 1), i % 2 == 0 ? 150 : 500});
        }
        return points;
    }
}
