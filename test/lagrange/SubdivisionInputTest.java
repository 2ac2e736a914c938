package lagrange;

import static lagrange.SubdivisionFixtures.combine;
import static lagrange.SubdivisionFixtures.parse;
import static lagrange.SubdivisionFixtures.refused;
import static lagrange.SubdivisionFixtures.wiggle;
import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import lagrange.SubdivisionFixtures.Scheme;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.junit.jupiter.params.provider.EnumSource;

/** Every scheme on repeated points, no points, one point, and bad input. */
class SubdivisionInputTest {

    /** A double click repeats a point: the repeats merge, and the result is that of the rest. */
    @ParameterizedTest
    @CsvSource({
        "0 0; 0 0; 10 0; 20 5, 0 0; 10 0; 20 5",
        "0 0; 10 0; 10 0; 10 0; 20 5; 20 5, 0 0; 10 0; 20 5",
        "0 1; -0 1; 5 5; 0 1; 0 1, 0 1; 5 5; 0 1",   // 0.0 and -0.0 are one place
        "7 7; 7 7; 7 7, 7 7",
    })
    void repeatedClicksAreMerged(String clicks, String distinct) {
        for (Scheme scheme : Scheme.values()) {
            for (int levels = 0; levels <= Subdivision.MAX_LEVELS; levels++) {
                double[][] refined = scheme.refine(parse(clicks), levels);
                assertArrayEquals(scheme.refine(parse(distinct), levels), refined);
                assertEquals((parse(distinct).length - 1) * (1 << levels) + 1, refined.length);
            }
        }
    }

    /**
     * Distinct points that are nearly repeated: a step of 1e-11 after one of 1e6 vanishes in
     * t = 1e6 + 1e-11, and a step of 1e-310 next to steps of 1 would get weights near 1e310.
     * Neither may break Neville or give NaN; the points stay (they are not equal).
     */
    @ParameterizedTest
    @CsvSource({
        "0 0; 1e6 0; 1e6 1e-11; 2e6 0; 3e6 1",
        "0 0; 1e-310 0; 1 1; 2 0; 3 1",   // the tiny edge before an edge
        "3 1; 2 0; 1 1; 1e-310 0; 0 0",   // the tiny edge after an edge
    })
    void nearlyRepeatedPointsStillGiveFinitePoints(String nearRepeats) {
        double[][] points = parse(nearRepeats);
        for (Scheme scheme : Scheme.values()) {
            double[][] refined = scheme.refine(points, 4);
            assertEquals(4 * 16 + 1, refined.length);
            for (int k = 0; k < refined.length; k++) {
                assertTrue(Double.isFinite(refined[k][0]) && Double.isFinite(refined[k][1]),
                        scheme + ", point " + k);
            }
            for (int i = 0; i < points.length; i++) {
                if (scheme.interpolates() || i == 0 || i == points.length - 1) {
                    assertArrayEquals(points[i], refined[16 * i], scheme + ", point " + i);
                }
            }
        }
    }

    /**
     * A neighbour behind an edge of 2^-50 of the span is left out: Neville over the other
     * neighbours, whose t steps are integers here. The negligible edge itself gets its midpoint.
     */
    @ParameterizedTest
    @CsvSource({
        "-0x1p-50 0; 0 0; 0 3; 4 3; 4 8, 1, 1, 3 4",   // P0 dropped behind the first edge
        "4 8; 4 3; 0 3; 0 0; -0x1p-50 0, 2, 1, 4 3",   // P4 dropped behind the last edge
        "0 0; 0 3; 0x1p-50 3; 3 3; 3 7, 0, 0, 3",      // P2 dropped: P0, P1 alone, a line
        // an edge of exactly 2^-40 of the span, 1 of 1 + 2^39 + (2^39 - 1), is negligible too
        "0 0; 1 0; 1 0x1p39; 0x1p39 0x1p39, 1, 1, 549755813888 549755813887",
        "0x1p39 0x1p39; 1 0x1p39; 1 0; 0 0, 1, 0, 549755813887 549755813888",
    })
    void theNeighbourBehindANegligibleEdgeIsLeftOut(String polyline, int edge, int first,
            String tSteps) {
        double[][] points = parse(polyline);
        String[] steps = tSteps.split(" ");
        double[] ts = new double[steps.length + 1];
        for (int k = 1; k < ts.length; k++) {
            ts[k] = ts[k - 1] + Double.parseDouble(steps[k - 1]);
        }
        double middle = (ts[edge - first] + ts[edge - first + 1]) / 2;
        double[][] refined = Subdivision.refine(points, 1);
        assertArrayEquals(combine(Neville.weights(ts, middle), points, first),
                refined[2 * edge + 1]);
        for (int e = 0; e < points.length - 1; e++) {
            if (Math.abs(points[e + 1][0] - points[e][0]) == 0x1p-50) {
                assertArrayEquals(combine(new double[] {1.0 / 2, 1.0 / 2}, points, e),
                        refined[2 * e + 1], "the negligible edge " + e);
            }
        }
    }

    /** An edge of exactly 2^-40 of its span, 1 of 1 + (2^40 - 1), gets its plain midpoint. */
    @Test
    void anEdgeOfExactlyTheNegligibleLengthGetsItsMidpoint() {
        double[][] points = parse("0 0; 1 0; 1 1099511627775");
        assertArrayEquals(new double[] {1.0 / 2, 0}, Subdivision.refine(points, 1)[1]);
    }

    @ParameterizedTest
    @EnumSource(Scheme.class)
    void noPointsGiveNoneAndOnePointGivesACopyOfIt(Scheme scheme) {
        assertEquals(0, scheme.refine(new double[0][], 3).length);
        double[] only = {4, -2, 1};
        for (int levels = 0; levels <= Subdivision.MAX_LEVELS; levels++) {
            double[][] refined = scheme.refine(new double[][] {only}, levels);
            assertArrayEquals(new double[][] {{4, -2, 1}}, refined);
            assertNotSame(only, refined[0]);
        }
    }

    /** jSpline moves its vertices in place: in its own copies, never the caller's. */
    @ParameterizedTest
    @EnumSource(Scheme.class)
    void inputsAreNotModifiedNorShared(Scheme scheme) {
        String polyline = "0 0; 0 0; 3 4; 6 0; 9 4; 1e300 -1e300";
        double[][] points = parse(polyline);
        double[][] refined = scheme.refine(points, 3);
        assertArrayEquals(parse(polyline), points);
        for (double[] point : refined) {
            point[0] = 99;
        }
        assertArrayEquals(parse(polyline), points);
        assertNotSame(points[0], scheme.refine(points, 0)[0]);
    }

    @ParameterizedTest
    @EnumSource(Scheme.class)
    void levelsOutOfRangeAreRefused(Scheme scheme) {
        for (int levels : new int[] {-1, Subdivision.MAX_LEVELS + 1, Integer.MIN_VALUE,
                Integer.MAX_VALUE}) {
            String message = refused(() -> scheme.refine(wiggle(3), levels));
            assertTrue(message.contains("levels is " + levels) && message.contains("8"), message);
        }
    }

    @ParameterizedTest
    @EnumSource(Scheme.class)
    void missingOrMisshapenPointsAreRefused(Scheme scheme) {
        assertTrue(refused(() -> scheme.refine(null, 1)).contains("points is null"));
        assertTrue(refused(() -> scheme.refine(new double[][] {{1, 2}, null}, 1))
                .contains("point 1 is null"));
        assertTrue(refused(() -> scheme.refine(new double[][] {{}}, 1))
                .contains("point 0 has no coordinates"));
        String mixed = refused(() -> scheme.refine(new double[][] {{1, 2}, {3, 4}, {5, 6, 7}}, 1));
        assertTrue(mixed.contains("point 2 has 3 coordinates but point 0 has 2"), mixed);
    }

    @ParameterizedTest
    @CsvSource({"0, 0, NaN", "2, 1, Infinity", "3, 0, -Infinity"})
    void nonFiniteCoordinatesAreRefusedByPlace(int point, int coordinate, double bad) {
        double[][] points = wiggle(4);
        points[point][coordinate] = bad;
        for (Scheme scheme : Scheme.values()) {
            String message = refused(() -> scheme.refine(points, 2));
            assertTrue(message.contains("point " + point + ", coordinate " + coordinate)
                    && message.contains(String.valueOf(bad)), message);
        }
    }

    @Test
    void aMissingParametrizationOrANonFiniteSIsRefused() {
        assertEquals("parametrization is null",
                refused(() -> Subdivision.refine(wiggle(3), 1, null)));
        for (double s : new double[] {Double.NaN, Double.POSITIVE_INFINITY,
                Double.NEGATIVE_INFINITY}) {
            String message = refused(() -> Subdivision.jSpline(wiggle(3), 1, s));
            assertEquals("s is " + s + ": it must be a finite number", message);
        }
        // levels are checked first, as in refine
        assertTrue(
                refused(() -> Subdivision.jSpline(wiggle(3), -1, Double.NaN)).contains("levels"));
        assertTrue(refused(() -> Subdivision.refine(null, -1, null)).contains("levels"));
    }
}
