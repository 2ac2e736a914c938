package lagrange;

import static lagrange.SubdivisionFixtures.wiggle;
import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.junit.jupiter.params.provider.ValueSource;

/** refine against closed forms: the four-point scheme, lines, two points, 1-D, counts. */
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
}
