package lagrange;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.junit.jupiter.params.provider.ValueSource;

/** Subdivision against closed forms: the four-point scheme, lines, counts, motions, bad input. */
class SubdivisionTest {

    /** Round-off of double, relative to the size of the coordinates. */
    private static final double ROUND_OFF = 1e-12;

    /**
     * A zig-zag (k dx, (k mod 2) dy) in 2-D (dz = 0) or 3-D: every edge has length
     * sqrt(dx^2 + dy^2 + dz^2), an integer in each row, so the t-values, the weights and the
     * combinations of integer coordinates are dyadic fractions with few bits: all exact.
     */
    @ParameterizedTest
    @CsvSource({
        "3, 4, 0, 3",   // edges of length 5, two end edges only
        "3, 4, 0, 6",
        "5, 12, 0, 7",  // length 13
        "8, 15, 0, 5",  // length 17
        "1, 0, 0, 4",   // a straight line of unit steps
        "1, 2, 2, 6",   // 3-D, length 3
        "2, 6, 3, 5",   // 3-D, length 7
    })
    void equalEdgesGiveTheFourPointWeightsExactly(int dx, int dy, int dz, int count) {
        double[][] zigzag = new double[count][];
        for (int k = 0; k < count; k++) {
            zigzag[k] = dz == 0 ? new double[] {k * dx, k % 2 * dy}
                    : new double[] {k * dx, k % 2 * dy, k * dz};
        }
        double[][] refined = Subdivision.refine(zigzag, 1);
        int last = count - 1;
        for (int d = 0; d < zigzag[0].length; d++) {
            // first edge: (3 P0 + 6 P1 - P2) / 8; last edge: (3 Pm-1 + 6 Pm-2 - Pm-3) / 8
            assertEquals((3 * zigzag[0][d] + 6 * zigzag[1][d] - zigzag[2][d]) / 8,
                    refined[1][d], 0);
            assertEquals((3 * zigzag[last][d] + 6 * zigzag[last - 1][d] - zigzag[last - 2][d]) / 8,
                    refined[2 * last - 1][d], 0);
            for (int i = 1; i < last - 1; i++) {
                // inside: (-P(i-1) + 9 P(i) + 9 P(i+1) - P(i+2)) / 16
                double expected = (-zigzag[i - 1][d] + 9 * zigzag[i][d] + 9 * zigzag[i + 1][d]
                        - zigzag[i + 2][d]) / 16;
                assertEquals(expected, refined[2 * i + 1][d], 0, "edge " + i + ", coordinate " + d);
            }
        }
    }

    /**
     * The vertices of a regular polygon (radius r, centre c, angle step h) as an open polyline:
     * inside, the four-point point lies on the edge's bisector at radius
     * r (9 cos(h/2) - cos(3h/2)) / 8; at the ends it is (3 P0 + 6 P1 - P2) / 8.
     */
    @ParameterizedTest
    @CsvSource({"5, 100, 0, 0", "8, 1, 3, -2", "12, 250, 300, 300", "30, 200, 300, 300"})
    void regularPolygonFollowsTheFourPointScheme(int sides, double r, double cx, double cy) {
        double h = 2 * Math.PI / sides;
        double[][] vertices = new double[sides][];
        for (int k = 0; k < sides; k++) {
            vertices[k] = new double[] {cx + r * Math.cos(k * h), cy + r * Math.sin(k * h)};
        }
        double[][] refined = Subdivision.refine(vertices, 1);
        double tolerance = ROUND_OFF * (r + Math.abs(cx) + Math.abs(cy));
        double insideRadius = r * (9 * Math.cos(h / 2) - Math.cos(3 * h / 2)) / 8;
        for (int i = 1; i < sides - 2; i++) {
            double bisector = (i + 0.5) * h;
            assertEquals(cx + insideRadius * Math.cos(bisector), refined[2 * i + 1][0], tolerance);
            assertEquals(cy + insideRadius * Math.sin(bisector), refined[2 * i + 1][1], tolerance);
        }
        for (int d = 0; d < 2; d++) {
            assertEquals((3 * vertices[0][d] + 6 * vertices[1][d] - vertices[2][d]) / 8,
                    refined[1][d], tolerance);
        }
    }

    /** Points O + s_k D on a line, unevenly spaced and turning back: the curve stays on it. */
    @ParameterizedTest
    @CsvSource({
        "0, 0, 1, 0, 0 1 3 4 8",
        "10, -5, 3, 7, 0 2 1 5 6",         // turns back: t still grows along the polyline
        "300, 300, -1, 1, 0 0.5 3 3.25 10 11 0",
        "1e6, 2e6, 5, -12, 0 1 2 100 101",
    })
    void pointsOnALineStayOnIt(double ox, double oy, double dx, double dy, String steps) {
        String[] s = steps.split(" ");
        double[][] points = new double[s.length][];
        for (int k = 0; k < s.length; k++) {
            double along = Double.parseDouble(s[k]);
            points[k] = new double[] {ox + along * dx, oy + along * dy};
        }
        double scale = Math.abs(ox) + Math.abs(oy) + 11 * Math.hypot(dx, dy);
        for (double[] p : Subdivision.refine(points, 5)) {
            // distance to the line: |cross(P - O, D)| / |D|
            double off = ((p[0] - ox) * dy - (p[1] - oy) * dx) / Math.hypot(dx, dy);
            assertEquals(0, off, ROUND_OFF * scale);
        }
    }

    /** Two points: one round gives the exact midpoint, L rounds the points a + (b - a) k / 2^L. */
    @ParameterizedTest
    @CsvSource({
        "0, 0, 0, 8, 0, 0, 3",
        "1.5, -2, 7, 4, 0.25, 1e3, 5",
        "-300, 1e-3, 2, 600, 0.1, 2, 8",
    })
    void twoPointsGiveEvenlySpacedPoints(double ax, double ay, double az, double bx, double by,
            double bz, int levels) {
        double[] a = {ax, ay, az};
        double[] b = {bx, by, bz};
        assertArrayEquals(new double[][] {a, {(ax + bx) / 2, (ay + by) / 2, (az + bz) / 2}, b},
                Subdivision.refine(new double[][] {a, b}, 1));
        double[][] refined = Subdivision.refine(new double[][] {a, b}, levels);
        int n = 1 << levels;
        assertEquals(n + 1, refined.length);
        for (int k = 0; k <= n; k++) {
            for (int d = 0; d < 3; d++) {
                double scale = Math.abs(a[d]) + Math.abs(b[d]);
                assertEquals(a[d] + (b[d] - a[d]) * k / n, refined[k][d], ROUND_OFF * scale);
            }
        }
    }

    /** In 1-D the t-values are |x| steps: steps 0, 1, 0, 1, 0 of length 1 give the weights. */
    @Test
    void oneDimensionalPointsFollowTheScheme() {
        double[][] upDown = {{0}, {1}, {0}, {1}, {0}};
        // ends (3*0 + 6*1 - 0) / 8 = 0.75; inside (-1 + 9*0 + 9*1 - 0) / 16 = 0.5
        assertArrayEquals(new double[][] {{0}, {0.75}, {1}, {0.5}, {0}, {0.5}, {1}, {0.75}, {0}},
                Subdivision.refine(upDown, 1));
        // monotone: t = x - x0, so x(t) is linear and every new point is a midpoint
        double[][] rising = Subdivision.refine(new double[][] {{0}, {1}, {3}, {6}, {10}}, 4);
        for (int k = 0; k < rising.length; k++) {
            int corner = k / 16;
            double start = corner * (corner + 1) / 2.0; // 0, 1, 3, 6, 10: the triangular numbers
            double expected = corner == 4 ? 10 : start + (corner + 1) * (k % 16) / 16.0;
            assertEquals(expected, rising[k][0], ROUND_OFF * 10, "point " + k);
        }
    }

    @ParameterizedTest
    @CsvSource({"2, 0, 2", "2, 1, 3", "3, 3, 17", "4, 2, 13", "5, 8, 1025", "30, 8, 7425"})
    void mPointsBecomeMMinusOneTimesTwoToTheLevelsPlusOne(int m, int levels, int expected) {
        assertEquals(expected, Subdivision.refine(wiggle(m), levels).length);
    }

    @ParameterizedTest
    @ValueSource(ints = {0, 1, 2, 3, 5, 8})
    void originalsAreKeptExactlyAtEveryTwoToTheLevelsThPlace(int levels) {
        double[][] points = wiggle(9);
        double[][] refined = Subdivision.refine(points, levels);
        for (int i = 0; i < points.length; i++) {
            assertArrayEquals(points[i], refined[i << levels], 0, "point " + i);
        }
    }

    /** refine(M P) = M refine(P) for M = rotation by angle, uniform scale, then translation. */
    @ParameterizedTest
    @CsvSource({
        "0.5, 1, 0, 0, 4",
        "2, 3.5, 100, -40, 6",
        "-1.2, 0.01, 1e3, 1e3, 8",
        "3.1, 250, 0, 7, 3",
    })
    void rigidMotionWithScaleCommutesWithRefine(double angle, double scale, double tx, double ty,
            int levels) {
        double[][] points = wiggle(12);
        double cos = scale * Math.cos(angle);
        double sin = scale * Math.sin(angle);
        double[][] moved = new double[points.length][];
        for (int i = 0; i < points.length; i++) {
            moved[i] = move(points[i], cos, sin, tx, ty);
        }
        double[][] refined = Subdivision.refine(points, levels);
        double[][] refinedMoved = Subdivision.refine(moved, levels);
        double size = Math.abs(tx) + Math.abs(ty) + scale * 20;
        for (int k = 0; k < refined.length; k++) {
            assertArrayEquals(move(refined[k], cos, sin, tx, ty), refinedMoved[k],
                    ROUND_OFF * size);
        }
    }

    /** Scaling by 2^k is exact, and so is every step inside: bit for bit, at 1e200 or 1e-200. */
    @ParameterizedTest
    @ValueSource(ints = {-664, -100, 1, 100, 664})
    void scalingByAPowerOfTwoCommutesExactly(int exponent) {
        double[][] points = wiggle(7);
        double[][] scaled = new double[points.length][];
        for (int i = 0; i < points.length; i++) {
            scaled[i] = new double[] {
                Math.scalb(points[i][0], exponent), Math.scalb(points[i][1], exponent)};
        }
        double[][] refined = Subdivision.refine(points, 6);
        double[][] refinedScaled = Subdivision.refine(scaled, 6);
        for (int k = 0; k < refined.length; k++) {
            assertEquals(Math.scalb(refined[k][0], exponent), refinedScaled[k][0], 0);
            assertEquals(Math.scalb(refined[k][1], exponent), refinedScaled[k][1], 0);
        }
    }

    /** A double click repeats a point: the repeats merge, and the result is that of the rest. */
    @ParameterizedTest
    @CsvSource({
        "0 0; 0 0; 10 0; 20 5, 0 0; 10 0; 20 5",
        "0 0; 10 0; 10 0; 10 0; 20 5; 20 5, 0 0; 10 0; 20 5",
        "0 1; -0 1; 5 5; 0 1; 0 1, 0 1; 5 5; 0 1",   // 0.0 and -0.0 are one place
        "7 7; 7 7; 7 7, 7 7",
    })
    void repeatedClicksAreMerged(String clicks, String distinct) {
        for (int levels = 0; levels <= Subdivision.MAX_LEVELS; levels++) {
            double[][] refined = Subdivision.refine(parse(clicks), levels);
            assertArrayEquals(Subdivision.refine(parse(distinct), levels), refined);
            assertEquals((parse(distinct).length - 1) * (1 << levels) + 1, refined.length);
            for (double[] p : refined) {
                assertTrue(Double.isFinite(p[0]) && Double.isFinite(p[1]), "finite at " + levels);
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
        double[][] refined = Subdivision.refine(points, 4);
        assertEquals(4 * 16 + 1, refined.length);
        for (int k = 0; k < refined.length; k++) {
            assertTrue(Double.isFinite(refined[k][0]) && Double.isFinite(refined[k][1]),
                    "point " + k);
        }
        for (int i = 0; i < points.length; i++) {
            assertArrayEquals(points[i], refined[16 * i]);
        }
    }

    @Test
    void noPointsGiveNoneAndOnePointGivesACopyOfIt() {
        assertEquals(0, Subdivision.refine(new double[0][], 3).length);
        double[] only = {4, -2, 1};
        for (int levels = 0; levels <= Subdivision.MAX_LEVELS; levels++) {
            double[][] refined = Subdivision.refine(new double[][] {only}, levels);
            assertArrayEquals(new double[][] {{4, -2, 1}}, refined);
            assertNotSame(only, refined[0]);
        }
    }

    @Test
    void inputsAreNotModifiedNorShared() {
        double[][] points = parse("0 0; 0 0; 3 4; 6 0; 9 4");
        double[][] before = parse("0 0; 0 0; 3 4; 6 0; 9 4");
        double[][] refined = Subdivision.refine(points, 3);
        assertArrayEquals(before, points);
        refined[0][0] = 99;
        refined[refined.length - 1][1] = 99;
        assertArrayEquals(before, points);
        assertNotSame(points[0], Subdivision.refine(points, 0)[0]);
    }

    @ParameterizedTest
    @ValueSource(ints = {-1, Subdivision.MAX_LEVELS + 1, Integer.MIN_VALUE, Integer.MAX_VALUE})
    void levelsOutOfRangeAreRefused(int levels) {
        String message = refused(wiggle(3), levels);
        assertTrue(message.contains("levels is " + levels) && message.contains("8"), message);
    }

    @Test
    void missingOrMisshapenPointsAreRefused() {
        assertTrue(refused(null, 1).contains("points is null"));
        assertTrue(refused(new double[][] {{1, 2}, null}, 1).contains("point 1 is null"));
        assertTrue(refused(new double[][] {{}}, 1).contains("point 0 has no coordinates"));
        String mixed = refused(new double[][] {{1, 2}, {3, 4}, {5, 6, 7}}, 1);
        assertTrue(mixed.contains("point 2 has 3 coordinates but point 0 has 2"), mixed);
    }

    @ParameterizedTest
    @CsvSource({"0, 0, NaN", "2, 1, Infinity", "3, 0, -Infinity"})
    void nonFiniteCoordinatesAreRefusedByPlace(int point, int coordinate, double bad) {
        double[][] points = wiggle(4);
        points[point][coordinate] = bad;
        String message = refused(points, 2);
        assertTrue(message.contains("point " + point + ", coordinate " + coordinate)
                && message.contains(String.valueOf(bad)), message);
    }

    private static String refused(double[][] points, int levels) {
        return assertThrows(IllegalArgumentException.class,
                () -> Subdivision.refine(points, levels)).getMessage();
    }

    /** m distinct points of a wavy, unevenly spaced polyline. */
    private static double[][] wiggle(int m) {
        double[][] points = new double[m][];
        for (int k = 0; k < m; k++) {
            points[k] = new double[] {k * 1.7 + Math.sin(k), 3 * Math.cos(1.3 * k)};
        }
        return points;
    }

    /** "x y; x y; ..." as points. */
    private static double[][] parse(String points) {
        String[] rows = points.split(";");
        double[][] parsed = new double[rows.length][];
        for (int i = 0; i < rows.length; i++) {
            String[] xy = rows[i].trim().split(" ");
            parsed[i] = new double[] {Double.parseDouble(xy[0]), Double.parseDouble(xy[1])};
        }
        return parsed;
    }

    private static double[] move(double[] p, double cos, double sin, double tx, double ty) {
        return new double[] {cos * p[0] - sin * p[1] + tx, sin * p[0] + cos * p[1] + ty};
    }
}
