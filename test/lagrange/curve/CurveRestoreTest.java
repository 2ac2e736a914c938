package lagrange.curve;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Optional;
import lagrange.Subdivision;
import lagrange.mode.Area;
import org.junit.jupiter.api.Test;

/** A saved curve comes back by the curve's own rules, or is refused and changes nothing. */
class CurveRestoreTest {

    private final SubdivisionCurve curve = new SubdivisionCurve(new Area(10, 94, 590, 524));

    private static CurveState state(int levels, CurveState.Point... points) {
        return new CurveState(List.of(points), levels, "chordal", Optional.empty(), false);
    }

    private static CurveState.Point p(double x, double y) {
        return new CurveState.Point(x, y);
    }

    private String described() {
        StringBuilder all = new StringBuilder("level " + curve.levels() + ":");
        for (int i = 0; i < curve.size(); i++) {
            all.append(" (").append(curve.x(i)).append(", ").append(curve.y(i)).append(")");
        }
        return all.toString();
    }

    @Test
    void pointsAndLevelComeBackAndTheCurveIsRefinedAgain() {
        curve.press(300, 300);
        curve.key('x', 0, 0);
        curve.press(5, 5); // outside: a notice, which opening clears
        assertEquals("", curve.restore(state(2, p(100, 200), p(300, 250), p(500, 200))));
        assertEquals("level 2: (100.0, 200.0) (300.0, 250.0) (500.0, 200.0)", described());
        assertEquals(2 * 4 + 1, curve.refined().length);
        assertEquals("", curve.message());
        curve.drag(400, 400);
        assertEquals(100, curve.x(0), "the press before opening holds nothing after it");
    }

    @Test
    void pointsJustOffTheAreaAreClampedInAsAClickThereWouldBe() {
        assertEquals("", curve.restore(state(0, p(0, 84), p(600, 534))));
        assertEquals("level 0: (10.0, 94.0) (590.0, 524.0)", described());
        assertEquals("", curve.restore(state(Subdivision.MAX_LEVELS)));
        assertEquals("level 8:", described());
    }

    @Test
    void aRefusedStateChangesNothing() {
        curve.press(300, 300);
        String before = described();
        assertRefused("levels is -1: the level of subdivision stays between 0 and 8", state(-1, p(100, 200)));
        assertRefused("levels is 9", state(9));
        assertRefused("point 1 at (100.0, 534.5) is far off the window", state(3, p(100, 200), p(100, 534.5)));
        assertRefused("point 0 at (-0.5, 200.0) is far off", state(3, p(-0.5, 200)));
        assertRefused("far off", state(3, p(600.5, 200)));
        assertRefused("far off", state(3, p(100, 83.5)));
        assertEquals(before, described());
    }

    private void assertRefused(String part, CurveState state) {
        String refusal = curve.restore(state);
        assertTrue(refusal.contains(part), refusal);
    }

    @Test
    void theSchemesComeBackAndEveryCurveIsComputedAgain() {
        curve.restore(state(3, p(100, 200), p(120, 205), p(300, 250), p(500, 200)));
        double[][] chordal = curve.curves().points(Scheme.LECTURE);
        curve.curves().points(Scheme.J_SPLINE);
        CurveState schemes = new CurveState(List.of(p(100, 200), p(120, 205), p(300, 250), p(500, 200)), 3,
                "uniform", Optional.of(new CurveState.JSpline(true, 1.5)), true);
        assertEquals("", curve.restore(schemes));
        CurveSettings settings = curve.settings();
        assertEquals(Subdivision.Parametrization.UNIFORM, settings.parametrization());
        assertEquals(1.5, settings.s());
        assertTrue(settings.shows(Scheme.J_SPLINE) && settings.shows(Scheme.GLOBAL));
        double[][] points = {{100, 200}, {120, 205}, {300, 250}, {500, 200}};
        double[][] uniform = curve.curves().points(Scheme.LECTURE);
        assertTrue(java.util.Arrays.deepEquals(Subdivision.refine(points, 3, Subdivision.Parametrization.UNIFORM),
                uniform), "the lecture's curve with the restored t-values, not the cached chordal one");
        assertTrue(!java.util.Arrays.deepEquals(chordal, uniform), "uniform differs from chordal at the short edge");
        assertTrue(java.util.Arrays.deepEquals(Subdivision.jSpline(points, 3, 1.5), curve.curves().points(Scheme.J_SPLINE)),
                "the J-spline with the restored s");
    }

    @Test
    void sIsKeptToTheQuartersWithinMinusOneToThreeAsTheKeysKeepIt() {
        assertEquals(0.5, restoredS(0.6), "the nearest quarter");
        assertEquals(0.75, restoredS(0.7));
        assertEquals(3, restoredS(7), "at most 3");
        assertEquals(-1, restoredS(-9), "at least -1");
    }

    @Test
    void aFileWithoutSchemesHidesThemAndKeepsS() {
        curve.key('j', 0, 0);
        curve.key('g', 0, 0);
        curve.key(']', 0, 0);
        assertEquals("", curve.restore(state(2, p(100, 200), p(300, 250))));
        assertTrue(curve.settings().shows(Scheme.J_SPLINE), "no jSpline field: the J-spline stays as it was");
        assertTrue(!curve.settings().shows(Scheme.GLOBAL), "global false: hidden");
        assertEquals(0.75, curve.settings().s());
    }

    @Test
    void theCatmullRomCurveIsShownAsTheFileSaysAndHiddenInOlderFiles() {
        List<CurveState.Point> points = List.of(p(100, 200), p(120, 205), p(300, 250), p(500, 200));
        assertEquals("", curve.restore(new CurveState(points, 2, "chordal", Optional.empty(), false, true)));
        assertTrue(curve.settings().shows(Scheme.CATMULL_ROM));
        double[][] clicked = {{100, 200}, {120, 205}, {300, 250}, {500, 200}};
        assertTrue(java.util.Arrays.deepEquals(lagrange.CatmullRom.sample(clicked, 4, 0.5),
                curve.curves().points(Scheme.CATMULL_ROM)), "centripetal, 2^level samples an edge");
        assertEquals("", curve.restore(state(2, p(100, 200), p(300, 250))));
        assertTrue(!curve.settings().shows(Scheme.CATMULL_ROM), "a file without the field: hidden");
    }

    private double restoredS(double s) {
        curve.restore(new CurveState(List.of(p(100, 200), p(300, 250)), 2, "chordal",
                Optional.of(new CurveState.JSpline(false, s)), false));
        return curve.settings().s();
    }
}
