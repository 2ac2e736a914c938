package lagrange;

import static lagrange.SubdivisionFixtures.combine;
import static lagrange.SubdivisionFixtures.parse;
import static lagrange.SubdivisionFixtures.wiggle;
import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;

import lagrange.Subdivision.Parametrization;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.junit.jupiter.params.provider.ValueSource;

/** Subdivision.jSpline against the closed forms of J_s (Rossignac and Schaefer 2008). */
class JSplineTest {

    /** Round-off of double, relative to the size of the coordinates. */
    private static final double ROUND_OFF = 1e-12;

    /** Small integers with few bits, so that every rule below is exact for an s with few bits. */
    private static final double[][] ZIGZAG = parse("0 0; 4 8; 8 -4; 20 4; 24 24; 16 32; 0 40");

    /**
     * One round: inner vertex (s V_j-1 + (8 - 2s) V_j + s V_j+1) / 8, inner edge
     * (-(1-s) V_j-1 + (9-s) V_j + (9-s) V_j+1 - (1-s) V_j+2) / 16, first edge
     * ((3+s) V_0 + (6-2s) V_1 - (1-s) V_2) / 8, last edge its mirror, end vertices kept.
     */
    @ParameterizedTest
    @ValueSource(doubles = {0, 0.5, 1, 1.5, 2, -0.25, 0.75, 3})
    void oneRoundFollowsTheClosedForms(double s) {
        double[][] refined = Subdivision.jSpline(ZIGZAG, 1, s);
        int last = ZIGZAG.length - 1;
        double[] vertex = {s / 8, (8 - 2 * s) / 8, s / 8};
        double[] inside = {-(1 - s) / 16, (9 - s) / 16, (9 - s) / 16, -(1 - s) / 16};
        double[] start = {(3 + s) / 8, (6 - 2 * s) / 8, -(1 - s) / 8};
        double[] end = {-(1 - s) / 8, (6 - 2 * s) / 8, (3 + s) / 8};
        assertArrayEquals(ZIGZAG[0], refined[0]);
        assertArrayEquals(ZIGZAG[last], refined[2 * last]);
        assertArrayEquals(combine(start, ZIGZAG, 0), refined[1]);
        assertArrayEquals(combine(end, ZIGZAG, last - 2), refined[2 * last - 1]);
        for (int j = 1; j < last; j++) {
            assertArrayEquals(combine(vertex, ZIGZAG, j - 1), refined[2 * j], "vertex " + j);
        }
        for (int j = 1; j < last - 1; j++) {
            assertArrayEquals(combine(inside, ZIGZAG, j - 1), refined[2 * j + 1], "edge " + j);
        }
    }

    /** J_1 is the cubic B-spline: vertices (1, 6, 1) / 8, edge midpoints. */
    @Test
    void oneIsTheCubicBSpline() {
        double[][] refined = Subdivision.jSpline(ZIGZAG, 1, 1);
        for (int j = 0; j < ZIGZAG.length - 1; j++) {
            assertArrayEquals(combine(new double[] {1.0 / 2, 1.0 / 2}, ZIGZAG, j),
                    refined[2 * j + 1]);
        }
        for (int j = 1; j < ZIGZAG.length - 1; j++) {
            assertArrayEquals(combine(new double[] {1.0 / 8, 6.0 / 8, 1.0 / 8}, ZIGZAG, j - 1),
                    refined[2 * j]);
        }
    }

    /**
     * J_1.5 is the quintic B-spline, of mask (1, 6, 15, 20, 15, 6, 1) / 32: vertices
     * (3, 10, 3) / 16, edges (1, 15, 15, 1) / 32.
     */
    @Test
    void oneAndAHalfIsTheQuinticBSpline() {
        double[][] refined = Subdivision.jSpline(ZIGZAG, 1, 3.0 / 2);
        for (int j = 1; j < ZIGZAG.length - 1; j++) {
            assertArrayEquals(combine(new double[] {3.0 / 16, 10.0 / 16, 3.0 / 16}, ZIGZAG, j - 1),
                    refined[2 * j]);
        }
        for (int j = 1; j < ZIGZAG.length - 2; j++) {
            double[] edge = {1.0 / 32, 15.0 / 32, 15.0 / 32, 1.0 / 32};
            assertArrayEquals(combine(edge, ZIGZAG, j - 1), refined[2 * j + 1]);
        }
    }

    /**
     * J_0 is refine(UNIFORM), end edges included: (3, 6, -1) / 8 is (V_0 + V_1) / 2 - D_1, the
     * end rule D_0 = D_1 at s = 0. On integers below 2^10 every round adds at most 4 bits (the
     * sixteenths), so 8 rounds stay within 53 bits: both are exact, and equal to the bit.
     */
    @ParameterizedTest
    @ValueSource(ints = {0, 1, 2, 5, 8})
    void zeroIsTheUniformFourPointScheme(int levels) {
        double[][] pixels = parse("10 10; 300 20; 310 590; 20 400; 599 0; 598 1");
        assertArrayEquals(Subdivision.refine(pixels, levels, Parametrization.UNIFORM),
                Subdivision.jSpline(pixels, levels, 0));
        double[][] points = wiggle(9);
        double[][] uniform = Subdivision.refine(points, levels, Parametrization.UNIFORM);
        double[][] jZero = Subdivision.jSpline(points, levels, 0);
        for (int k = 0; k < uniform.length; k++) {
            assertArrayEquals(uniform[k], jZero[k], ROUND_OFF * 20, "point " + k);
        }
    }

    /** The end vertices stay to the bit, the sign of a zero included, for any s. */
    @ParameterizedTest
    @ValueSource(doubles = {0, 1, 1.5, -0.5})
    void theEndsStayToTheBit(double s) {
        double[][] points = parse("-0 -0; 3 7; 8 -2; 12 9; 0.1 -0");
        double[][] refined = Subdivision.jSpline(points, 5, s);
        assertArrayEquals(points[0], refined[0]);
        assertArrayEquals(points[4], refined[refined.length - 1]);
    }

    /** Two points have no inner vertex and no D: their segment, cut evenly, for every s. */
    @ParameterizedTest
    @CsvSource({"0, 3", "1, 5", "1.5, 8", "-7, 2", "100, 4"})
    void twoPointsGiveTheirSegment(double s, int levels) {
        double[] a = {-3, 5, 1};
        double[] b = {13, -11, 2};
        double[][] refined = Subdivision.jSpline(new double[][] {a, b}, levels, s);
        int n = 1 << levels;
        assertEquals(n + 1, refined.length);
        for (int k = 0; k <= n; k++) {
            for (int d = 0; d < 3; d++) {
                assertEquals(a[d] + (b[d] - a[d]) * k / n, refined[k][d], 0, "point " + k);
            }
        }
    }

    /** Evenly spaced points on a line have D = 0: they stay, and the new points are midpoints. */
    @ParameterizedTest
    @CsvSource({"0.5, 3", "1, 4", "2, 6"})
    void evenlySpacedPointsStayEvenlySpaced(double s, int levels) {
        double[][] line = parse("1 2; 4 6; 7 10; 10 14; 13 18");
        double[][] refined = Subdivision.jSpline(line, levels, s);
        int n = 1 << levels;
        for (int k = 0; k < refined.length; k++) {
            assertArrayEquals(new double[] {1 + 3.0 * k / n, 2 + 4.0 * k / n}, refined[k],
                    ROUND_OFF * 20, "point " + k);
        }
    }

    @ParameterizedTest
    @CsvSource({"2, 0, 2", "2, 1, 3", "3, 3, 17", "4, 2, 13", "5, 8, 1025", "30, 8, 7425"})
    void mPointsBecomeMMinusOneTimesTwoToTheLevelsPlusOne(int m, int levels, int expected) {
        double[][] refined = Subdivision.jSpline(wiggle(m), levels, 1.0 / 2);
        assertEquals(expected, refined.length);
        assertArrayEquals(wiggle(m)[0], refined[0]);
        assertArrayEquals(wiggle(m)[m - 1], refined[expected - 1]);
    }
}
