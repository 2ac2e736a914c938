package lagrange.curve;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import lagrange.mode.Area;
import org.junit.jupiter.api.Test;

/**
 * The global polynomial goes through at most {@link GlobalCurve#MOST_POINTS} points: a file of
 * more with it shown is refused, 'g' does not show it with more, and no click adds a point past
 * the bound while it is shown. Found by SnapshotFuzzTest's seed of 1,000 points
 * (SnapshotFuzzTestInputs/curveSnapshot/thousand-points-every-scheme-deepest-level.json), whose
 * first frame took minutes.
 */
class GlobalCurveLimitTest {

    private static final Area AREA = new Area(10, 122, 590, 520);
    private final SubdivisionCurve curve = new SubdivisionCurve(AREA);

    /** n points on a zigzag inside the area, the first 100 each farther than a grab from every other. */
    private static List<CurveState.Point> points(int n) {
        List<CurveState.Point> points = new ArrayList<>();
        for (int i = 0; i < n; i++) {
            points.add(new CurveState.Point(x(i), i % 2 == 0 ? 200 : 400));
        }
        return points;
    }

    private static double x(int i) {
        return 20 + i % 100 * 5.5;
    }

    private static CurveState state(int n, boolean global) {
        return new CurveState(points(n), 3, "chordal", Optional.empty(), global);
    }

    @Test
    void aFileOfMorePointsWithTheGlobalPolynomialShownIsRefused() {
        assertEquals("", curve.restore(state(GlobalCurve.MOST_POINTS, true)), "at the bound");
        assertTrue(curve.settings().shows(Scheme.GLOBAL));
        assertEquals((GlobalCurve.MOST_POINTS - 1) * GlobalCurve.MIN_SAMPLES_PER_EDGE + 1,
                curve.curves().points(Scheme.GLOBAL).length, "8 samples an edge, then the last");
        assertEquals("global is true with 101 points: the global polynomial goes through at most 100",
                curve.restore(state(GlobalCurve.MOST_POINTS + 1, true)));
        assertEquals(GlobalCurve.MOST_POINTS, curve.size(), "nothing changed");
        assertEquals("", curve.restore(state(1000, false)), "hidden, any number of points");
        assertEquals(1000, curve.size());
    }

    @Test
    void gDoesNotShowItThroughMorePoints() {
        curve.restore(state(GlobalCurve.MOST_POINTS + 1, false));
        curve.key('g', 0, 0);
        assertFalse(curve.settings().shows(Scheme.GLOBAL));
        assertEquals(GlobalCurve.TOO_MANY, curve.message());
        curve.restore(state(GlobalCurve.MOST_POINTS, false));
        curve.key('G', 0, 0);
        assertTrue(curve.settings().shows(Scheme.GLOBAL), "at the bound it shows");
        curve.key('g', 0, 0);
        assertFalse(curve.settings().shows(Scheme.GLOBAL), "and hides with any number");
    }

    @Test
    void noClickAddsAPointPastTheBoundWhileItIsShown() {
        curve.restore(state(GlobalCurve.MOST_POINTS, true));
        assertEquals(SubdivisionCurve.SWINGS, curve.message(), "the window's first frame says it swings out");
        curve.press(500, 300);
        curve.release();
        assertEquals(GlobalCurve.MOST_POINTS, curve.size());
        assertEquals(GlobalCurve.TOO_MANY, curve.message());
        curve.press(x(0), 200);
        assertEquals(0, curve.held(), "a click on a point still takes it, the first too");
        curve.release();
        curve.press(x(4), 200);
        assertEquals(4, curve.held());
        curve.release();
        curve.key('g', 0, 0);
        curve.press(500, 300);
        assertEquals(GlobalCurve.MOST_POINTS + 1, curve.size(), "hidden, the click adds");
        assertTrue(GlobalCurve.TOO_MANY.startsWith("the global polynomial goes through at most 100 points"));
    }
}
