package lagrange;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

class PolylineTest {

    private static final double TOLERANCE = 0.25;

    private static double[][] line(int m) {
        double[][] points = new double[m][];
        for (int k = 0; k < m; k++) {
            points[k] = new double[] {10 + 2 * k, 20 + k};
        }
        return points;
    }

    @ParameterizedTest(name = "{0} points, runs of at most {1}")
    @CsvSource({"100, 16", "100, 1000", "17, 16", "2, 4"})
    void aStraightLineKeepsOnlyItsEndsAndOneVertexPerRun(int m, int maxRun) {
        float[] xs = new float[m];
        float[] ys = new float[m];
        int count = Polyline.simplify(line(m), m, TOLERANCE, maxRun, xs, ys);
        assertEquals(1 + (int) Math.ceil((m - 1) / (double) maxRun), count);
        assertEquals(10, xs[0]);
        assertEquals(10 + 2 * (m - 1), xs[count - 1]);
    }

    @Test
    void thePointsAUserPlacedAreAlwaysKeptExactly() {
        double[][] points = line(33);
        float[] xs = new float[33];
        float[] ys = new float[33];
        int count = Polyline.simplify(points, 8, TOLERANCE, 1000, xs, ys);
        assertEquals(5, count, "0, 8, 16, 24, 32");
        for (int i = 0; i < count; i++) {
            assertEquals(points[8 * i][0], xs[i]);
            assertEquals(points[8 * i][1], ys[i]);
        }
    }

    @ParameterizedTest(name = "radius {0}")
    @CsvSource({"3", "20", "250"})
    void everyLeftOutPointOfACircleLiesWithinTheToleranceOfTheDrawing(double radius) {
        int m = 2001;
        double[][] points = new double[m][];
        for (int k = 0; k < m; k++) {
            double a = 2 * Math.PI * k / (m - 1);
            points[k] = new double[] {300 + radius * Math.cos(a), 300 + radius * Math.sin(a)};
        }
        float[] xs = new float[m];
        float[] ys = new float[m];
        int count = Polyline.simplify(points, m - 1, TOLERANCE, 64, xs, ys);
        assertTrue(count < m / 4, "a circle needs far fewer vertices: " + count);
        for (double[] p : points) {
            double nearest = Double.MAX_VALUE;
            for (int i = 1; i < count; i++) {
                nearest = Math.min(nearest, toSegment(p, xs[i - 1], ys[i - 1], xs[i], ys[i]));
            }
            // float vertices round by at most 3e-5 pixel here
            assertTrue(nearest <= TOLERANCE + 1e-4, "a point strays " + nearest);
        }
    }

    private static double toSegment(double[] p, double ax, double ay, double bx, double by) {
        double dx = bx - ax;
        double dy = by - ay;
        double s = Math.max(0, Math.min(1, ((p[0] - ax) * dx + (p[1] - ay) * dy) / (dx * dx + dy * dy)));
        return Math.hypot(p[0] - ax - s * dx, p[1] - ay - s * dy);
    }

    @Test
    void aSharpTurnIsKept() {
        double[][] points = {{0, 0}, {10, 0}, {20, 0}, {20, 10}, {20, 20}};
        float[] xs = new float[5];
        float[] ys = new float[5];
        int count = Polyline.simplify(points, 100, TOLERANCE, 100, xs, ys);
        assertEquals(3, count);
        assertEquals(20, xs[1]);
        assertEquals(0, ys[1]);
    }

    @Test
    void badArgumentsAreRefused() {
        float[] room = new float[5];
        assertThrows(IllegalArgumentException.class, () -> Polyline.simplify(line(6), 1, TOLERANCE, 4, room, room));
        assertThrows(IllegalArgumentException.class, () -> Polyline.simplify(line(5), 0, TOLERANCE, 4, room, room));
        assertThrows(IllegalArgumentException.class, () -> Polyline.simplify(line(5), 1, 0, 4, room, room));
        assertThrows(IllegalArgumentException.class, () -> Polyline.simplify(line(5), 1, TOLERANCE, 0, room, room));
        assertEquals(0, Polyline.simplify(new double[0][], 1, TOLERANCE, 4, room, room));
    }
}
