package lagrange;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Combinators;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import net.jqwik.api.constraints.DoubleRange;
import net.jqwik.api.constraints.IntRange;

/** Invariants of refine on random bounded polylines of dimension 1 to 3, with repeated points. */
class SubdivisionPropertiesTest {

    /**
     * Round-off of double relative to the size of the coordinates, some hundred operations of
     * 1.1e-16 each, per unit of the ratio of the longest to the shortest edge: the Lagrange
     * weights of near-double nodes grow with that ratio and amplify the round-off of the moved
     * points (a ratio of 181 was seen to cost 1.2e-12; equal edges stay below 1e-14).
     */
    private static final double ROUND_OFF_PER_EDGE_RATIO = 1e-13;

    @Property
    void refineNeverYieldsNaNOrInfinity(@ForAll("polylines") double[][] points,
            @ForAll @IntRange(min = 0, max = Subdivision.MAX_LEVELS) int levels) {
        for (double[] point : Subdivision.refine(points, levels)) {
            for (double coordinate : point) {
                assertTrue(Double.isFinite(coordinate), () -> "got " + coordinate);
            }
        }
    }

    @Property
    void mergedPointsBecomeMMinusOneTimesTwoToTheLevelsPlusOne(
            @ForAll("polylines") double[][] points,
            @ForAll @IntRange(min = 0, max = Subdivision.MAX_LEVELS) int levels) {
        int m = withoutRepeats(points).size();
        int expected = m == 0 ? 0 : (m - 1) * (1 << levels) + 1;
        assertEquals(expected, Subdivision.refine(points, levels).length);
    }

    @Property
    void originalsAreKeptExactly(@ForAll("polylines") double[][] points,
            @ForAll @IntRange(min = 0, max = Subdivision.MAX_LEVELS) int levels) {
        List<double[]> corners = withoutRepeats(points);
        double[][] refined = Subdivision.refine(points, levels);
        for (int i = 0; i < corners.size(); i++) {
            assertArrayEquals(corners.get(i), refined[i << levels], 0, "point " + i);
        }
    }

    /**
     * refine(M P) = M refine(P) for M = rotation in the plane of x and y, scale, translation, to
     * round-off. On clicked pixels, whose edges are 1 to 1,000 long, so that the ratio of edge
     * lengths, and with it the round-off, stays bounded.
     */
    @Property
    void rigidMotionWithScaleCommutesWithRefine(@ForAll("clicks") double[][] points,
            @ForAll @IntRange(min = 0, max = 5) int levels,
            @ForAll @DoubleRange(min = -4, max = 4) double angle,
            @ForAll @DoubleRange(min = 0.01, max = 100) double scale,
            @ForAll @DoubleRange(min = -1000, max = 1000) double shift) {
        double cos = scale * Math.cos(angle);
        double sin = scale * Math.sin(angle);
        double[][] moved = new double[points.length][];
        for (int i = 0; i < points.length; i++) {
            moved[i] = move(points[i], cos, sin, shift);
        }
        double[][] refined = Subdivision.refine(points, levels);
        double[][] refinedMoved = Subdivision.refine(moved, levels);
        assertEquals(refined.length, refinedMoved.length);
        double size = 0;
        for (double[] point : refinedMoved) {
            for (double coordinate : point) {
                size = Math.max(size, Math.abs(coordinate));
            }
        }
        double tolerance = ROUND_OFF_PER_EDGE_RATIO * edgeRatio(withoutRepeats(points)) * size;
        for (int k = 0; k < refined.length; k++) {
            assertArrayEquals(move(refined[k], cos, sin, shift), refinedMoved[k], tolerance);
        }
    }

    /** Up to 12 points in [-1000, 1000]^d with 3 decimals, d = 1 to 3, some repeated. */
    @Provide
    Arbitrary<double[][]> polylines() {
        return withRepeats(Arbitraries.doubles().between(-1000, 1000).ofScale(3));
    }

    /** Up to 12 pixels in [0, 600]^d, d = 1 to 3, some repeated: what a user clicks. */
    @Provide
    Arbitrary<double[][]> clicks() {
        return withRepeats(Arbitraries.integers().between(0, 600).map(Integer::doubleValue));
    }

    /** Each point repeated 1 to 3 times in a row, as a double (or triple) click does. */
    private static Arbitrary<double[][]> withRepeats(Arbitrary<Double> coordinate) {
        return Arbitraries.integers().between(1, 3).flatMap(dimension -> {
            Arbitrary<double[]> point = coordinate.list().ofSize(dimension)
                    .map(list -> list.stream().mapToDouble(Double::doubleValue).toArray());
            Arbitrary<Integer> repeats = Arbitraries.integers().between(1, 3);
            return Combinators.combine(point, repeats).as(Repeated::new).list().ofMaxSize(12)
                    .map(SubdivisionPropertiesTest::expand);
        });
    }

    private record Repeated(double[] point, int times) {
    }

    private static double[][] expand(List<Repeated> clicks) {
        List<double[]> points = new ArrayList<>();
        for (Repeated click : clicks) {
            for (int k = 0; k < click.times(); k++) {
                points.add(click.point().clone());
            }
        }
        return points.toArray(new double[0][]);
    }

    /** The points, leaving out each one equal (==, coordinate-wise) to the one before it. */
    private static List<double[]> withoutRepeats(double[][] points) {
        List<double[]> kept = new ArrayList<>();
        for (double[] point : points) {
            if (kept.isEmpty() || !samePlace(kept.get(kept.size() - 1), point)) {
                kept.add(point);
            }
        }
        return kept;
    }

    /** The longest edge over the shortest, 1 for fewer than two points. */
    private static double edgeRatio(List<double[]> points) {
        double shortest = Double.POSITIVE_INFINITY;
        double longest = 0;
        for (int i = 1; i < points.size(); i++) {
            double squares = 0;
            for (int d = 0; d < points.get(i).length; d++) {
                double step = points.get(i)[d] - points.get(i - 1)[d];
                squares += step * step;
            }
            shortest = Math.min(shortest, Math.sqrt(squares));
            longest = Math.max(longest, Math.sqrt(squares));
        }
        return points.size() < 2 ? 1 : longest / shortest;
    }

    private static boolean samePlace(double[] a, double[] b) {
        for (int d = 0; d < a.length; d++) {
            if (a[d] != b[d]) {
                return false;
            }
        }
        return true;
    }

    /** Rotates x and y, scales every coordinate, shifts every coordinate. */
    private static double[] move(double[] p, double cos, double sin, double shift) {
        double[] moved = new double[p.length];
        double scale = Math.hypot(cos, sin);
        for (int d = 0; d < p.length; d++) {
            moved[d] = scale * p[d] + shift;
        }
        moved[0] = (p.length > 1 ? cos * p[0] - sin * p[1] : scale * p[0]) + shift;
        if (p.length > 1) {
            moved[1] = sin * p[0] + cos * p[1] + shift;
        }
        return moved;
    }
}
