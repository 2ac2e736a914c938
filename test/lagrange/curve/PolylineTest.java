package lagrange.curve;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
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
        int[] kept = new int[m];
        int count = Polyline.simplify(line(m), m, TOLERANCE, maxRun, kept);
        assertEquals(1 + (int) Math.ceil((m - 1) / (double) maxRun), count);
        assertEquals(0, kept[0]);
        assertEquals(m - 1, kept[count - 1]);
    }

    @Test
    void thePointsAUserPlacedAreAlwaysKeptExactly() {
        int[] kept = new int[33];
        int count = Polyline.simplify(line(33), 8, TOLERANCE, 1000, kept);
        assertArrayEquals(new int[] {0, 8, 16, 24, 32}, java.util.Arrays.copyOf(kept, count));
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
        int[] kept = new int[m];
        int count = Polyline.simplify(points, m - 1, TOLERANCE, 64, kept);
        assertTrue(count < m / 4, "a circle needs far fewer vertices: " + count);
        // each left-out point lies within the tolerance of the chord that replaces it
        for (int i = 1; i < count; i++) {
            double[] a = points[kept[i - 1]];
            double[] b = points[kept[i]];
            for (int j = kept[i - 1] + 1; j < kept[i]; j++) {
                double distance = toSegment(points[j], a[0], a[1], b[0], b[1]);
                assertTrue(distance <= TOLERANCE, "point " + j + " strays " + distance);
            }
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
        int[] kept = new int[5];
        assertEquals(3, Polyline.simplify(points, 100, TOLERANCE, 100, kept));
        assertArrayEquals(new int[] {0, 2, 4}, java.util.Arrays.copyOf(kept, 3), "the corner (20, 0) stays");
    }

    @Test
    void badArgumentsAreRefused() {
        int[] room = new int[5];
        assertThrows(IllegalArgumentException.class, () -> Polyline.simplify(line(6), 1, TOLERANCE, 4, room));
        assertThrows(IllegalArgumentException.class, () -> Polyline.simplify(line(5), 0, TOLERANCE, 4, room));
        assertThrows(IllegalArgumentException.class, () -> Polyline.simplify(line(5), 1, 0, 4, room));
        assertThrows(IllegalArgumentException.class, () -> Polyline.simplify(line(5), 1, TOLERANCE, 0, room));
        assertEquals(0, Polyline.simplify(new double[0][], 1, TOLERANCE, 4, room));
    }

    @ParameterizedTest(name = "{0}")
    @CsvSource({
        // a point behind the chord's start, on its line: 5 from the segment, 0 from the line
        "'behind the start', -5, 0, 1",
        // behind the start and off its line: 0.28 from the start, though within 0.25 of the line and along it
        "'behind the start, off the line', -0.2, 0.2, 1",
        "'beyond the end, off the line', 10.2, 0.2, 1",
        // beyond the chord's end, on its line
        "'beyond the end', 15, 0, 1",
        // just behind the start or beyond the end: within the tolerance of that end
        "'just behind the start', -0.1, 0, 0",
        "'just beyond the end', 10.1, 0, 0",
        // beside the chord: just inside the tolerance and just past it
        "'0.2 beside', 5, 0.2, 0",
        "'0.3 beside', 5, 0.3, 1",
        "'0.2 on the other side', 5, -0.2, 0",
        "'0.3 on the other side', 5, -0.3, 1",
        // exactly the tolerance away is not farther than it
        "'exactly the tolerance', 5, 0.25, 0",
    })
    void aPointIsKeptWhenItsDistanceToTheChordExceedsTheToleranceOnEitherSide(String where, double x, double y,
            int keptBetween) {
        double[][] points = {{0, 0}, {x, y}, {10, 0}};
        int[] kept = new int[3];
        int count = Polyline.simplify(points, 100, TOLERANCE, 100, kept);
        assertEquals(2 + keptBetween, count, where);
    }

    @Test
    void beyondTheEndOfASlantedChordTheDistanceIsToThatEnd() {
        // 0.1 beyond (10, 10) along x and y: 0.14 from the end, kept out; 0.3 beyond: 0.42, kept
        int[] kept = new int[3];
        assertEquals(2, Polyline.simplify(new double[][] {{0, 0}, {10.1, 10.1}, {10, 10}}, 100, TOLERANCE, 100, kept));
        assertEquals(3, Polyline.simplify(new double[][] {{0, 0}, {10.3, 10.3}, {10, 10}}, 100, TOLERANCE, 100, kept));
    }

    @Test
    void aChordThatReturnsToItsStartMeasuresFromThatPoint() {
        // the chord from point 0 to point 2 has no length: point 1, 10 away, must be kept
        double[][] points = {{0, 0}, {10, 0}, {0, 0}};
        int[] kept = new int[3];
        assertEquals(3, Polyline.simplify(points, 100, TOLERANCE, 100, kept));
    }

    @Test
    void theSmallestKeepEveryAndMaxRunAreAllowed() {
        int[] kept = new int[4];
        assertEquals(4, Polyline.simplify(line(4), 1, TOLERANCE, 100, kept), "keepEvery 1 keeps every point");
        assertEquals(4, Polyline.simplify(line(4), 100, TOLERANCE, 1, kept), "maxRun 1 keeps every point");
        assertEquals(0, Polyline.simplify(new double[0][], 1, Polyline.MIN_TOLERANCE, 1, kept), "the smallest tolerance");
    }

    @Test
    void aToleranceWhoseSquareWouldUnderflowIsRefused() {
        int[] kept = new int[3];
        double[][] points = {{0, 0}, {1, 0x1p-499}, {2, 0}};
        assertThrows(IllegalArgumentException.class,
                () -> Polyline.simplify(points, 100, Math.nextDown(Polyline.MIN_TOLERANCE), 100, kept));
        // 2^-499 beside the chord: farther than the smallest tolerance, 2^-500, within 2^-498
        assertEquals(3, Polyline.simplify(points, 100, Polyline.MIN_TOLERANCE, 100, kept));
        assertEquals(2, Polyline.simplify(points, 100, 0x1p-498, 100, kept));
    }

    @ParameterizedTest(name = "{0}")
    @CsvSource({"'beside the chord', 1e200, 1e-10", "'behind the start', -1e200, 0", "'beyond the end', 3e200, 0"})
    void aVertexWhoseSquaredDistanceOverflowsIsKept(String where, double x, double y) {
        // the global polynomial swings this far off the window: what is kept there is never seen
        double[][] points = {{0, 0}, {x, y * 1e200}, {2e200, 0}};
        int[] kept = new int[3];
        assertEquals(3, Polyline.simplify(points, 100, TOLERANCE, 100, kept), where);
    }
}
