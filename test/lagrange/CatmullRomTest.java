package lagrange;

import static lagrange.SubdivisionFixtures.parse;
import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.junit.jupiter.params.provider.ValueSource;

/** CatmullRom.sample against closed forms: the line, the points themselves, the uniform (-1, 9, 9, -1)/16. */
class CatmullRomTest {

    /** Round-off of double, relative to the size of the coordinates (tens here). */
    private static final double ROUND_OFF = 1e-12;

    private static final double[][] ZIGZAG = parse("0 0; 4 8; 8 -4; 20 4; 24 24; 16 32; 0 40");
    /** Every edge 5 long, at four angles: evenly spaced knots for every alpha. */
    private static final double[][] EVEN = parse("0 0; 3 4; 6 0; 10 3; 13 7; 17 4");

    /** Collinear, evenly spaced points: the curve is the line, each edge cut into perEdge equal steps. */
    @ParameterizedTest
    @ValueSource(doubles = {0, 0.5, 1})
    void collinearEvenlySpacedPointsGiveTheLine(double alpha) {
        double[][] line = parse("1 2; 4 6; 7 10; 10 14; 13 18"); // P(u) = (1 + 3u, 2 + 4u)
        int perEdge = 8;
        double[][] curve = CatmullRom.sample(line, perEdge, alpha);
        assertEquals(4 * perEdge + 1, curve.length);
        for (int k = 0; k < curve.length; k++) {
            double u = (double) k / perEdge;
            assertArrayEquals(new double[] {1 + 3 * u, 2 + 4 * u}, curve[k], 20 * ROUND_OFF, "sample " + k);
        }
    }

    /** Each segment starts exactly at its point and, evaluated at its knot's end, ends exactly at the next. */
    @ParameterizedTest
    @ValueSource(doubles = {0, 0.25, 0.5, 1})
    void eachSegmentPassesThroughItsEndPointsExactly(double alpha) {
        int perEdge = 5;
        double[][] curve = CatmullRom.sample(ZIGZAG, perEdge, alpha);
        for (int i = 0; i < ZIGZAG.length; i++) {
            assertArrayEquals(ZIGZAG[i], curve[i * perEdge], 0, "point " + i);
        }
        for (int i = 1; i + 2 < ZIGZAG.length; i++) {
            CatmullRom.Segment segment = new CatmullRom.Segment(ZIGZAG[i - 1], ZIGZAG[i], ZIGZAG[i + 1], ZIGZAG[i + 2], alpha);
            assertArrayEquals(ZIGZAG[i], segment.at(0, i), 0);
            assertArrayEquals(ZIGZAG[i + 1], segment.at(segment.length, i), 0, "segment " + i + "'s end");
        }
    }

    /**
     * alpha = 0, or evenly spaced points for any alpha: the middle of segment i is
     * (-P_i-1 + 9 P_i + 9 P_i+1 - P_i+2) / 16, with the phantom 2 P_0 - P_1 (and its mirror) at the ends.
     */
    @ParameterizedTest
    @CsvSource({"zigzag, 0", "even, 0", "even, 0.5", "even, 1"})
    void theMiddleOfASegmentIsTheUniformCubics(String points, double alpha) {
        double[][] given = points.equals("zigzag") ? ZIGZAG : EVEN;
        int m = given.length;
        double[][] curve = CatmullRom.sample(given, 2, alpha);
        for (int i = 0; i + 1 < m; i++) {
            for (int d = 0; d < 2; d++) {
                double before = i == 0 ? 2 * given[0][d] - given[1][d] : given[i - 1][d];
                double after = i + 2 == m ? 2 * given[m - 1][d] - given[m - 2][d] : given[i + 2][d];
                double middle = (-before + 9 * given[i][d] + 9 * given[i + 1][d] - after) / 16;
                assertEquals(middle, curve[2 * i + 1][d], 40 * ROUND_OFF, "segment " + i + ", coordinate " + d);
            }
        }
    }

    /**
     * Centripetal and chordal knots against the segment's Hermite form (Yuksel, Schaefer and Keyser
     * 2011), a formula that shares no operation with the pyramid: tangents
     * m1 = (t2 - t1) ((P1 - P0)/(t1 - t0) - (P2 - P0)/(t2 - t0) + (P2 - P1)/(t2 - t1)), m2 likewise.
     */
    @ParameterizedTest
    @ValueSource(doubles = {0.5, 1, 0.3})
    void unevenKnotsAgreeWithTheHermiteForm(double alpha) {
        int perEdge = 7;
        double[][] curve = CatmullRom.sample(ZIGZAG, perEdge, alpha);
        for (int i = 1; i + 2 < ZIGZAG.length; i++) {
            double[] p0 = ZIGZAG[i - 1];
            double[] p1 = ZIGZAG[i];
            double[] p2 = ZIGZAG[i + 1];
            double[] p3 = ZIGZAG[i + 2];
            double t1 = Math.pow(Math.hypot(p1[0] - p0[0], p1[1] - p0[1]), alpha);
            double t2 = t1 + Math.pow(Math.hypot(p2[0] - p1[0], p2[1] - p1[1]), alpha);
            double t3 = t2 + Math.pow(Math.hypot(p3[0] - p2[0], p3[1] - p2[1]), alpha);
            for (int k = 0; k < perEdge; k++) {
                double u = (double) k / perEdge;
                for (int d = 0; d < 2; d++) {
                    double m1 = (t2 - t1) * ((p1[d] - p0[d]) / t1 - (p2[d] - p0[d]) / t2 + (p2[d] - p1[d]) / (t2 - t1));
                    double m2 = (t2 - t1) * ((p2[d] - p1[d]) / (t2 - t1) - (p3[d] - p1[d]) / (t3 - t1)
                            + (p3[d] - p2[d]) / (t3 - t2));
                    double hermite = (2 * u * u * u - 3 * u * u + 1) * p1[d] + (u * u * u - 2 * u * u + u) * m1
                            + (-2 * u * u * u + 3 * u * u) * p2[d] + (u * u * u - u * u) * m2;
                    assertEquals(hermite, curve[i * perEdge + k][d], 100 * ROUND_OFF, "segment " + i + ", k " + k);
                }
            }
        }
    }

    @Test
    void countsAndSmallInputs() {
        assertEquals(0, CatmullRom.sample(new double[0][], 4, 0.5).length);
        double[][] one = {{3, 4}};
        double[][] copy = CatmullRom.sample(one, 4, 0.5);
        assertArrayEquals(one, copy);
        assertNotSame(one[0], copy[0]);
        assertEquals(1 * 16 + 1, CatmullRom.sample(parse("0 0; 1 1"), 16, 0.5).length);
        assertEquals(ZIGZAG.length, CatmullRom.sample(ZIGZAG, 1, 0.5).length, "perEdge 1: the points themselves");
        double[][] given = parse("0 0; 1 1; 3 0");
        double[][] before = parse("0 0; 1 1; 3 0");
        CatmullRom.sample(given, 3, 0.5);
        assertArrayEquals(before, given, "the input is not modified");
    }

    /** Two points: their segment, straight, with the phantoms on its line. */
    @Test
    void twoPointsGiveTheirSegment() {
        double[][] curve = CatmullRom.sample(parse("2 1; 6 9"), 4, 0.5);
        for (int k = 0; k <= 4; k++) {
            assertArrayEquals(new double[] {2 + k, 1 + 2 * k}, curve[k], 10 * ROUND_OFF);
        }
    }

    @Test
    void threeDimensionsAndOne() {
        double[][] curve = CatmullRom.sample(new double[][] {{0, 0, 0}, {1, 2, 3}, {2, 4, 6}}, 2, 0.5);
        assertArrayEquals(new double[] {0.5, 1, 1.5}, curve[1], ROUND_OFF);
        double[][] line = CatmullRom.sample(new double[][] {{0}, {2}, {4}}, 2, 1);
        assertArrayEquals(new double[] {3}, line[3], ROUND_OFF);
    }

    @ParameterizedTest
    @CsvSource(delimiter = '|', value = {
        "0 0; 1 1; 1 1; 2 0 | points[1] and points[2] are equal",
        "0 0; 0 0 | points[0] and points[1] are equal",
        "0 0; 1 NaN; 2 0 | points[1][1] is NaN",
        "0 0; 1 1; Infinity 0 | points[2][0] is Infinity",
    })
    void badPointsAreNamedByIndex(String points, String message) {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> CatmullRom.sample(parse(points), 4, 0.5));
        assertTrue(e.getMessage().contains(message), e.getMessage());
    }

    @Test
    void badArgumentsAreNamed() {
        double[][] points = parse("0 0; 1 1");
        assertMessage("perEdge is 0", () -> CatmullRom.sample(points, 0, 0.5));
        assertMessage("alpha is -0.25", () -> CatmullRom.sample(points, 2, -0.25));
        assertMessage("alpha is 1.5", () -> CatmullRom.sample(points, 2, 1.5));
        assertMessage("alpha is NaN", () -> CatmullRom.sample(points, 2, Double.NaN));
        assertMessage("points is null", () -> CatmullRom.sample(null, 2, 0.5));
        assertMessage("points[1] is null", () -> CatmullRom.sample(new double[][] {{0, 0}, null}, 2, 0.5));
        assertMessage("points[1] has 3 coordinates", () -> CatmullRom.sample(new double[][] {{0, 0}, {1, 1, 1}}, 2, 0.5));
        assertMessage("points[0] has 0 coordinates", () -> CatmullRom.sample(new double[][] {{}}, 2, 0.5));
        assertMessage("points[0] and points[1] are equal",
                () -> CatmullRom.sample(new double[][] {{0.0, 1}, {-0.0, 1}}, 2, 0.5));
        assertMessage("more samples than an array holds",
                () -> CatmullRom.sample(parse("0 0; 1 1; 2 0"), Integer.MAX_VALUE / 2, 0.5));
        // one point is always its own curve, however many samples an edge would get
        assertEquals(1, CatmullRom.sample(new double[][] {{1, 1}}, Integer.MAX_VALUE, 0.5).length);
        assertEquals(3, CatmullRom.sample(parse("0 0; 1 1; 2 0"), 1, 0).length, "alpha 0 is allowed");
        assertEquals(3, CatmullRom.sample(parse("0 0; 1 1; 2 0"), 1, 1).length, "alpha 1 is allowed");
    }

    /** Points near the double's limit: the phantom 2 P_0 - P_1 overflows, and the message says so. */
    @Test
    void aCurveBeyondTheDoubleRangeIsRefusedByName() {
        double big = Double.MAX_VALUE / 2;
        assertMessage("the Catmull-Rom segment from points[0] to points[1] leaves the double range",
                () -> CatmullRom.sample(new double[][] {{big, 0}, {-big, 0}}, 2, 0.5));
        assertMessage("from points[1] to points[2] leaves the double range",
                () -> CatmullRom.sample(new double[][] {{0, 0}, {1, 0}, {1.5 * big, 0}}, 2, 0.5)); // only the phantom overflows
    }

    private static void assertMessage(String expected, org.junit.jupiter.api.function.Executable call) {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, call);
        assertTrue(e.getMessage().contains(expected), e.getMessage());
    }
}
