package lagrange;

import static lagrange.SubdivisionFixtures.parse;
import static lagrange.SubdivisionFixtures.refused;
import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import lagrange.Subdivision.Parametrization;
import lagrange.SubdivisionFixtures.Scheme;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/**
 * Finite input never gives NaN or infinity: coordinates up to ±Double.MAX_VALUE give the curve
 * they define, or, where that curve itself leaves the double range, an IllegalArgumentException
 * that says so.
 */
class SubdivisionRangeTest {

    private static final double MAX = Double.MAX_VALUE;

    /** Round-off of double, relative to the size of the coordinates. */
    private static final double ROUND_OFF = 1e-15;

    /** 2^1000 scales the rows' small numbers to the huge ones: exactly, both ways. */
    private static final int HUGE = 1000;

    /**
     * Two points at the ends of the double range: their differences overflow, but not the
     * segment between them (to round-off: the second round weighs three points on it).
     */
    @Test
    void theWholeDoubleRangeIsOneSegment() {
        double[][] ends = {{-MAX, 0}, {MAX, -MAX}};
        double[][] expected = {
            {-MAX, 0}, {-MAX / 2, -MAX / 4}, {0, -MAX / 2}, {MAX / 2, -MAX / 4 * 3}, {MAX, -MAX}};
        for (Scheme scheme : Scheme.values()) {
            double[][] refined = scheme.refine(ends, 2);
            for (int k = 0; k < expected.length; k++) {
                assertArrayEquals(expected[k], refined[k], ROUND_OFF * MAX, scheme + ", " + k);
            }
        }
    }

    /**
     * Polylines of huge coordinates give the refined small polyline scaled up, to the bit
     * (2^1000 times a small number is exact), or an exception exactly where that overflows.
     */
    @ParameterizedTest
    @CsvSource({
        "-0x1.fffffffffffffp23 0; 0x1.fffffffffffffp23 0; 0 0x1.fffffffffffffp23",  // ±MAX
        "0 0; 0x1p23 0x1p23; 0x1p23 -0x1p23; 0 0x1p23; -0x1p23 -0x1p23",
        "0 0; 1 0x1.fffffffffffffp23; 2 0x1.fffffffffffffp23; 3 0",  // UNIFORM: 18/16 MAX
        "0x1p23; -0x1p23; 0x1p23; -0x1p23",
        "1e-300 0x1p23; 0x1p-30 -0x1p23; 1 0",   // a tiny coordinate beside huge ones
    })
    void hugeCoordinatesGiveTheScaledCurveOrSayItOverflows(String small) {
        double[][] points = parse(small);
        double[][] huge = new double[points.length][];
        for (int i = 0; i < points.length; i++) {
            huge[i] = scaled(points[i], HUGE);
        }
        for (Scheme scheme : Scheme.values()) {
            double[][] expected = scheme.refine(points, 3);
            boolean overflows = false;
            for (int k = 0; k < expected.length; k++) {
                expected[k] = scaled(expected[k], HUGE);
                for (double coordinate : expected[k]) {
                    overflows |= Double.isInfinite(coordinate);
                }
            }
            if (overflows) {
                String message = refused(() -> scheme.refine(huge, 3));
                assertTrue(message.contains("the curve through these points overflows the double "
                        + "range") && message.contains("scale the points down"), message);
            } else {
                double[][] refined = scheme.refine(huge, 3);
                for (int k = 0; k < refined.length; k++) {
                    assertArrayEquals(expected[k], refined[k], 0, scheme + ", point " + k);
                }
                for (int i = 0; i < huge.length; i++) {
                    if (scheme.interpolates() || i == 0 || i == huge.length - 1) {
                        assertArrayEquals(huge[i], refined[8 * i], "kept point " + i);
                    }
                }
            }
        }
    }

    /**
     * Huge coordinates are refined scaled down by a power of two, which rounds a subnormal one
     * beside them: the points a scheme keeps come back as given all the same.
     */
    @Test
    void tinyCoordinatesBesideHugeOnesAreKeptAsGiven() {
        double[][] points = {{MAX, Double.MIN_VALUE}, {-MAX, 1e-310}, {0, -3e-320}, {1, 5e-324}};
        for (Scheme scheme : Scheme.values()) {
            double[][] refined = scheme.refine(points, 2);
            for (int i = 0; i < points.length; i++) {
                if (scheme.interpolates() || i == 0 || i == points.length - 1) {
                    assertArrayEquals(points[i], refined[4 * i], scheme + ", point " + i);
                }
            }
            for (double[] point : refined) {
                assertEquals(0, point[1], 1e-300, scheme.toString());
            }
        }
    }

    /**
     * Up to 2^959 (= 2^(1023 - 64)) nothing is scaled: subnormal coordinates beside one of that
     * size keep their exact weights. Multiples of 16 MIN_VALUE make the sixteenths exact.
     */
    @Test
    void coordinatesUpTo2To959AreRefinedAsTheyAre() {
        double tiny = 16 * Double.MIN_VALUE;
        double[][] points = {{0, 0}, {0x1p959, 3 * tiny}, {0, 5 * tiny}, {0x1p959, -7 * tiny}};
        double[][] refined = Subdivision.refine(points, 1, Parametrization.UNIFORM);
        // the middle edge: (-P0 + 9 P1 + 9 P2 - P3) / 16, y = (27 + 45 + 7) tiny / 16
        assertEquals(79 * Double.MIN_VALUE, refined[3][1], 0);
    }

    /** The four-point scheme overshoots: 0, MAX, MAX, 0 would need 18/16 MAX between the two. */
    @Test
    void anOvershootBeyondTheRangeIsRefusedByPlace() {
        double[][] points = {{0, 0}, {1, MAX}, {2, MAX}, {3, 0}};
        String message = refused(() -> Subdivision.refine(points, 1, Parametrization.UNIFORM));
        assertEquals("refine (UNIFORM): the curve through these points overflows the double range"
                + " at refined point 3, coordinate 1 (beyond ±" + MAX + "); scale the points down",
                message);
        // the cubic B-spline stays within the hull of its points: never out of range
        for (double[] point : Subdivision.jSpline(points, 8, 1)) {
            assertTrue(point[1] >= 0 && point[1] <= MAX, "y = " + point[1]);
        }
    }

    /** A large s makes J_s grow without bound even on pixels: refused, naming s. */
    @ParameterizedTest
    @CsvSource({"1e300, 2", "-1e200, 2", "1e80, 8"})
    void aHugeSIsRefusedWhenTheCurveOverflows(double s, int levels) {
        double[][] points = parse("0 0; 100 300; 200 0; 300 300; 400 0");
        String message = refused(() -> Subdivision.jSpline(points, levels, s));
        assertTrue(message.startsWith("jSpline with s = " + s + ": the curve through these points "
                + "overflows the double range") && message.endsWith("or take a smaller |s|"),
                message);
    }

    private static double[] scaled(double[] point, int exponent) {
        double[] scaled = new double[point.length];
        for (int d = 0; d < point.length; d++) {
            scaled[d] = Math.scalb(point[d], exponent);
        }
        return scaled;
    }
}
