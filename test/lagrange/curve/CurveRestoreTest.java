package lagrange.curve;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.List;
import java.util.Optional;
import lagrange.mode.Area;
import org.junit.jupiter.api.Test;

/** A saved curve opens as written where the curve can show it, moved in with a word, or refused by name. */
class CurveRestoreTest {

    private static final Area AREA = new Area(10, 122, 590, 520);
    private final SubdivisionCurve curve = new SubdivisionCurve(AREA);

    private static CurveState state(int levels, Optional<CurveState.JSpline> jSpline, double... xys) {
        CurveState.Point[] points = new CurveState.Point[xys.length / 2];
        for (int i = 0; i < points.length; i++) {
            points[i] = new CurveState.Point(xys[2 * i], xys[2 * i + 1]);
        }
        return new CurveState(List.of(points), levels, "chordal", jSpline, false);
    }

    private static Optional<CurveState.JSpline> s(double s) {
        return Optional.of(new CurveState.JSpline(true, s));
    }

    private String described() {
        StringBuilder text = new StringBuilder(curve.levels() + " " + curve.settings().s() + " " + curve.size());
        for (int i = 0; i < curve.size(); i++) {
            text.append(" ").append(curve.x(i)).append(",").append(curve.y(i));
        }
        return text.toString();
    }

    private void assertRefused(String refusal, CurveState state) {
        String before = described();
        assertEquals(refusal, curve.restore(state));
        assertEquals(before, described(), "nothing changed");
    }

    @Test
    void anySInMinusOneToThreeIsTakenAsItIs() {
        for (double s : new double[] {0.33, -1, 3, 2.999, 0}) {
            assertEquals("", curve.restore(state(3, s(s), 100, 200, 300, 250)));
            assertEquals(s, curve.settings().s());
        }
    }

    @Test
    void anSOutsideIsRefusedNotClamped() {
        assertRefused("jSpline.s is 7: the J-spline is drawn for s from -1 to 3", state(3, s(7), 100, 200, 300, 250));
        assertRefused("jSpline.s is -1.5: the J-spline is drawn for s from -1 to 3", state(3, s(-1.5), 100, 200));
        assertRefused("jSpline.s is 3.0000000000000004: the J-spline is drawn for s from -1 to 3",
                state(3, s(Math.nextUp(3.0)), 100, 200));
    }

    @Test
    void aLevelOutsideIsRefused() {
        assertRefused("levels is 9: the level of subdivision stays between 0 and 8", state(9, Optional.empty(), 100, 200));
        assertRefused("levels is -1: the level of subdivision stays between 0 and 8", state(-1, Optional.empty()));
    }

    @Test
    void theEdgeLevelsOpenAndTheCurveIsRefinedToTheFilesLevel() {
        curve.press(400, 400);
        curve.release();
        assertEquals("", curve.restore(state(0, Optional.empty(), 100, 200, 300, 250)));
        assertEquals(2, curve.size(), "the file's points replace the curve's");
        assertEquals(2, curve.refined().length, "level 0: the points themselves");
        assertEquals("", curve.restore(state(8, Optional.empty(), 100, 200, 300, 250)));
        assertEquals(8, curve.levels());
        assertEquals(257, curve.refined().length, "(2 - 1) 2^8 + 1 points");
    }

    @Test
    void theSchemesShownAreTheFiles() {
        assertEquals("", curve.restore(new CurveState(List.of(new CurveState.Point(100, 200)), 3, "uniform",
                s(1.5), true)));
        assertEquals(true, curve.settings().shows(Scheme.J_SPLINE));
        assertEquals(true, curve.settings().shows(Scheme.GLOBAL));
        assertEquals(1.5, curve.settings().s());
        assertEquals("", curve.restore(new CurveState(List.of(new CurveState.Point(100, 200)), 3, "chordal",
                Optional.of(new CurveState.JSpline(false, 0.5)), false)));
        assertEquals(false, curve.settings().shows(Scheme.J_SPLINE));
        assertEquals(false, curve.settings().shows(Scheme.GLOBAL));
    }

    @Test
    void aPointInsideTheWindowOpensMovedIntoTheAreaAndSaysSo() {
        assertEquals("", curve.restore(state(3, Optional.empty(), 20, 100, 300, 250)));
        assertEquals(20, curve.x(0));
        assertEquals(122, curve.y(0));
        assertEquals("points[0] moved from (20, 100) to (20, 122), into the drawing area 10..590 x 122..520",
                curve.message());
        assertEquals("", curve.restore(state(3, Optional.empty(), 20, 200, 300, 250)));
        assertEquals("", curve.message());
    }

    @Test
    void aPointOffTheWindowIsRefusedAsWritten() {
        assertRefused("points[1] at (10, 1.0E308) is off the window (0..599 x 0..599)",
                state(3, Optional.empty(), 100, 200, 10, 1e308));
        assertRefused("points[0] at (-1, 200) is off the window (0..599 x 0..599)", state(3, Optional.empty(), -1, 200));
    }

    @Test
    void theCatmullRomCurveIsShownAsTheFileSaysAndHiddenInOlderFiles() {
        List<CurveState.Point> points = List.of(new CurveState.Point(100, 200), new CurveState.Point(120, 205),
                new CurveState.Point(300, 250), new CurveState.Point(500, 200));
        assertEquals("", curve.restore(new CurveState(points, 2, "chordal", Optional.empty(), false, true)));
        org.junit.jupiter.api.Assertions.assertTrue(curve.settings().shows(Scheme.CATMULL_ROM));
        double[][] clicked = {{100, 200}, {120, 205}, {300, 250}, {500, 200}};
        org.junit.jupiter.api.Assertions.assertTrue(java.util.Arrays.deepEquals(lagrange.CatmullRom.sample(clicked, 4, 0.5),
                curve.curves().points(Scheme.CATMULL_ROM)), "centripetal, 2^level samples an edge");
        assertEquals("", curve.restore(state(2, Optional.empty(), 100, 200, 300, 250)));
        org.junit.jupiter.api.Assertions.assertFalse(curve.settings().shows(Scheme.CATMULL_ROM),
                "a file without the field: hidden");
    }
}
