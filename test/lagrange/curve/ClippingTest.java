package lagrange.curve;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/** Segments against the rectangle 0..100 x 0..50. */
class ClippingTest {

    private static final double LEFT = 0;
    private static final double TOP = 0;
    private static final double RIGHT = 100;
    private static final double BOTTOM = 50;

    @ParameterizedTest(name = "({0}, {1})-({2}, {3}) shows ({4}, {5})-({6}, {7})")
    @CsvSource({
        // inside: unchanged
        "10, 10, 90, 40,   10, 10, 90, 40",
        // on the sides: still inside
        "0, 0, 100, 50,   0, 0, 100, 50",
        // across the left side, either way round
        "-50, 20, 50, 20,   0, 20, 50, 20",
        "50, 20, -50, 20,   50, 20, 0, 20",
        // across the right side, either way round
        "50, 20, 150, 20,   50, 20, 100, 20",
        "150, 20, 50, 20,   100, 20, 50, 20",
        // across the top and the bottom, either way round
        "40, -30, 40, 30,   40, 0, 40, 30",
        "40, 30, 40, 80,   40, 30, 40, 50",
        "40, 80, 40, 30,   40, 50, 40, 30",
        "40, 30, 40, -30,   40, 30, 40, 0",
        // through the whole rectangle, in and out: the diagonal y = x / 2 from (-100, -50)
        "-100, -50, 200, 100,   0, 0, 100, 50",
        // far beyond, as the global polynomial swings: only the part inside
        "50, 25, 50, 1e12,   50, 25, 50, 50",
    })
    void theVisiblePartIsKept(double x0, double y0, double x1, double y1,
            double vx0, double vy0, double vx1, double vy1) {
        double[] out = new double[4];
        assertTrue(Clipping.segment(x0, y0, x1, y1, LEFT, TOP, RIGHT, BOTTOM, out));
        // the crossings are computed: a few ulps of the larger coordinate
        assertArrayEquals(new double[] {vx0, vy0, vx1, vy1}, out, 1e-12 * Math.max(1, Math.abs(y1)));
    }

    @ParameterizedTest(name = "({0}, {1})-({2}, {3}) is not seen")
    @CsvSource({
        "-20, 10, -10, 40",
        "110, 10, 120, 40",
        "10, -20, 90, -10",
        "10, 60, 90, 70",
        // parallel to a side, just outside it
        "-1, 0, -1, 50",
        "101, 0, 101, 50",
        "0, -1, 100, -1",
        "0, 51, 100, 51",
        // crosses the lines of two sides but misses the corner
        "-10, 5, 5, -10",
        "95, 60, 110, 45",
    })
    void aSegmentOutsideShowsNothing(double x0, double y0, double x1, double y1) {
        assertFalse(Clipping.segment(x0, y0, x1, y1, LEFT, TOP, RIGHT, BOTTOM, new double[4]));
    }

    @Test
    void aSegmentTouchingACornerShowsThatPoint() {
        double[] out = new double[4];
        assertTrue(Clipping.segment(90, 60, 110, 40, LEFT, TOP, RIGHT, BOTTOM, out));
        assertArrayEquals(new double[] {100, 50, 100, 50}, out, 1e-12);
    }

    @Test
    void theEndsInsideAreKeptExactlyWhereRoundingWouldMoveThem() {
        // 1 + (1e-16 - 1) is not 1e-16 in double: an end inside must be the input's own
        double[] out = new double[4];
        assertTrue(Clipping.segment(1, 1, 1e-16, 1e-16, LEFT, TOP, RIGHT, BOTTOM, out));
        assertArrayEquals(new double[] {1, 1, 1e-16, 1e-16}, out, 0);
        assertTrue(1 + (1e-16 - 1) != 1e-16, "the case must need the exact end");
    }

    @Test
    void aSegmentAlongASideIsInside() {
        double[] out = new double[4];
        assertTrue(Clipping.segment(0, 10, 0, 40, LEFT, TOP, RIGHT, BOTTOM, out));
        assertArrayEquals(new double[] {0, 10, 0, 40}, out, 0);
        assertTrue(Clipping.segment(100, 10, 100, 40, LEFT, TOP, RIGHT, BOTTOM, out));
        assertTrue(Clipping.segment(10, 0, 40, 0, LEFT, TOP, RIGHT, BOTTOM, out));
        assertTrue(Clipping.segment(10, 50, 40, 50, LEFT, TOP, RIGHT, BOTTOM, out));
    }
}
