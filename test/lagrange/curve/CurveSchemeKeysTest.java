package lagrange.curve;

import static lagrange.curve.CurveFixtures.CLICKS;
import static lagrange.curve.CurveFixtures.clickAll;
import static lagrange.curve.CurveFixtures.keys;
import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import lagrange.CatmullRom;
import lagrange.Subdivision;
import lagrange.Subdivision.Parametrization;
import org.junit.jupiter.api.Test;

/** The keys of the curve mode's schemes: u, j, [ / ], c and g, and the curves with the settings they choose. */
class CurveSchemeKeysTest {

    private final SubdivisionCurve curve = new SubdivisionCurve(600, 600);
    private final Curves curves = curve.curves();

    @Test
    void uCyclesTheLecturesTValuesAndTheCurveFollows() {
        clickAll(curve, CLICKS);
        assertArrayEquals(Subdivision.refine(CLICKS, 3, Parametrization.CHORDAL), curve.refined());
        keys(curve, "u");
        assertEquals(Parametrization.CENTRIPETAL, curve.settings().parametrization());
        assertArrayEquals(Subdivision.refine(CLICKS, 3, Parametrization.CENTRIPETAL), curve.refined());
        keys(curve, "U");
        assertEquals(Parametrization.UNIFORM, curve.settings().parametrization(), "U acts as u");
        assertArrayEquals(Subdivision.refine(CLICKS, 3, Parametrization.UNIFORM), curve.refined());
        keys(curve, "u");
        assertEquals(Parametrization.CHORDAL, curve.settings().parametrization());
    }

    @Test
    void jShowsTheJSplineOfTheSamePointsLevelAndS() {
        clickAll(curve, CLICKS);
        keys(curve, "jR");
        assertTrue(curve.settings().shows(Scheme.J_SPLINE));
        assertArrayEquals(Subdivision.jSpline(CLICKS, 4, 0.5), curves.points(Scheme.J_SPLINE));
        keys(curve, "]]");
        assertArrayEquals(Subdivision.jSpline(CLICKS, 4, 1), curves.points(Scheme.J_SPLINE));
        assertEquals("", curve.message());
        keys(curve, "J");
        assertFalse(curve.settings().shows(Scheme.J_SPLINE), "J acts as j");
    }

    @Test
    void cShowsTheCentripetalCatmullRomCurveWithTheLecturesPointsPerEdge() {
        clickAll(curve, CLICKS);
        keys(curve, "c");
        assertTrue(curve.settings().shows(Scheme.CATMULL_ROM));
        assertArrayEquals(CatmullRom.sample(CLICKS, 8, 0.5), curves.points(Scheme.CATMULL_ROM));
        assertEquals(8, curves.step(Scheme.CATMULL_ROM));
        keys(curve, "R");
        assertArrayEquals(CatmullRom.sample(CLICKS, 16, 0.5), curves.points(Scheme.CATMULL_ROM), "2^level per edge");
        assertEquals(curve.refined().length, curves.points(Scheme.CATMULL_ROM).length, "as many as the lecture's curve");
        keys(curve, "rrrr");
        assertArrayEquals(CLICKS, curves.points(Scheme.CATMULL_ROM), "level 0: the points themselves");
        assertEquals("", curve.message());
        keys(curve, "C");
        assertFalse(curve.settings().shows(Scheme.CATMULL_ROM), "C acts as c");
    }

    /** A point dragged exactly onto its neighbour is one point, as the subdivisions merge it: no refusal. */
    @Test
    void aPointOnItsNeighbourIsMergedForCatmullRom() {
        clickAll(curve, CLICKS);
        keys(curve, "c");
        curve.press(CLICKS[2][0], CLICKS[2][1]);
        curve.drag(CLICKS[1][0], CLICKS[1][1]);
        double[][] merged = {CLICKS[0], CLICKS[1], CLICKS[3], CLICKS[4], CLICKS[5]};
        assertArrayEquals(CatmullRom.sample(merged, 8, 0.5), curves.points(Scheme.CATMULL_ROM));
        assertEquals(curve.refined().length, curves.points(Scheme.CATMULL_ROM).length);
    }

    @Test
    void sIsRefusedBeyondItsRangeAndAStepWhileHiddenSaysHowToSeeIt() {
        clickAll(curve, CLICKS);
        keys(curve, "]");
        assertEquals("s = 0.75: press j to show the J-spline", curve.message());
        keys(curve, "j");
        assertEquals("", curve.message(), "a message clears on the next key");
        keys(curve, "[[[[[[[");
        assertEquals(-1, curve.settings().s());
        assertEquals("", curve.message());
        keys(curve, "[");
        assertEquals("s stays between -1 and 3", curve.message());
        assertEquals(-1, curve.settings().s());
        keys(curve, "]");
        assertEquals(-0.75, curve.settings().s());
        assertEquals("", curve.message());
    }

    @Test
    void gShowsTheGlobalPolynomialThroughAllThePoints() {
        clickAll(curve, CLICKS);
        keys(curve, "g");
        assertTrue(curve.settings().shows(Scheme.GLOBAL));
        double[][] global = curves.points(Scheme.GLOBAL);
        int step = curves.step(Scheme.GLOBAL);
        for (int i = 0; i < CLICKS.length; i++) {
            assertArrayEquals(CLICKS[i], global[i * step], 1e-9, "through point " + i);
        }
        assertEquals(1 << 3, curves.step(Scheme.LECTURE));
        keys(curve, "G");
        assertFalse(curve.settings().shows(Scheme.GLOBAL), "G acts as g");
    }
}
