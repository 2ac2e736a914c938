package lagrange.curve;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import lagrange.CatmullRom;
import lagrange.Subdivision;
import lagrange.Subdivision.Parametrization;
import org.junit.jupiter.api.Test;

/** The curve mode's other schemes, driven by keys: which curves, with which settings, when computed. */
class CurveSchemesTest {

    private static final double[][] CLICKS = {{80, 470}, {150, 220}, {260, 330}, {360, 150}, {470, 300}, {540, 480}};
    private final SubdivisionCurve curve = new SubdivisionCurve(600, 600);
    private final Curves curves = curve.curves();

    private void clickAll(double[][] clicks) {
        for (double[] c : clicks) {
            curve.press(c[0], c[1]);
            curve.release();
        }
    }

    private void keys(String typed) {
        for (char key : typed.toCharArray()) {
            curve.key(key, 0, 0);
        }
    }

    @Test
    void uCyclesTheLecturesTValuesAndTheCurveFollows() {
        clickAll(CLICKS);
        assertArrayEquals(Subdivision.refine(CLICKS, 3, Parametrization.CHORDAL), curve.refined());
        keys("u");
        assertEquals(Parametrization.CENTRIPETAL, curve.settings().parametrization());
        assertArrayEquals(Subdivision.refine(CLICKS, 3, Parametrization.CENTRIPETAL), curve.refined());
        keys("U");
        assertEquals(Parametrization.UNIFORM, curve.settings().parametrization(), "U acts as u");
        assertArrayEquals(Subdivision.refine(CLICKS, 3, Parametrization.UNIFORM), curve.refined());
        keys("u");
        assertEquals(Parametrization.CHORDAL, curve.settings().parametrization());
    }

    @Test
    void jShowsTheJSplineOfTheSamePointsLevelAndS() {
        clickAll(CLICKS);
        keys("jR");
        assertTrue(curve.settings().shows(Scheme.J_SPLINE));
        assertArrayEquals(Subdivision.jSpline(CLICKS, 4, 0.5), curves.points(Scheme.J_SPLINE));
        keys("]]");
        assertArrayEquals(Subdivision.jSpline(CLICKS, 4, 1), curves.points(Scheme.J_SPLINE));
        assertEquals("", curve.message());
        keys("J");
        assertFalse(curve.settings().shows(Scheme.J_SPLINE), "J acts as j");
    }

    @Test
    void cShowsTheCentripetalCatmullRomCurveWithTheLecturesPointsPerEdge() {
        clickAll(CLICKS);
        keys("c");
        assertTrue(curve.settings().shows(Scheme.CATMULL_ROM));
        assertArrayEquals(CatmullRom.sample(CLICKS, 8, 0.5), curves.points(Scheme.CATMULL_ROM));
        assertEquals(8, curves.step(Scheme.CATMULL_ROM));
        keys("R");
        assertArrayEquals(CatmullRom.sample(CLICKS, 16, 0.5), curves.points(Scheme.CATMULL_ROM), "2^level per edge");
        assertEquals(curve.refined().length, curves.points(Scheme.CATMULL_ROM).length, "as many as the lecture's curve");
        keys("rrrr");
        assertArrayEquals(CLICKS, curves.points(Scheme.CATMULL_ROM), "level 0: the points themselves");
        assertEquals("", curve.message());
        keys("C");
        assertFalse(curve.settings().shows(Scheme.CATMULL_ROM), "C acts as c");
    }

    /** A point dragged exactly onto its neighbour is one point, as the subdivisions merge it: no refusal. */
    @Test
    void aPointOnItsNeighbourIsMergedForCatmullRom() {
        clickAll(CLICKS);
        keys("c");
        curve.press(CLICKS[2][0], CLICKS[2][1]);
        curve.drag(CLICKS[1][0], CLICKS[1][1]);
        double[][] merged = {CLICKS[0], CLICKS[1], CLICKS[3], CLICKS[4], CLICKS[5]};
        assertArrayEquals(CatmullRom.sample(merged, 8, 0.5), curves.points(Scheme.CATMULL_ROM));
        assertEquals(curve.refined().length, curves.points(Scheme.CATMULL_ROM).length);
    }

    /** A drag recomputes the Catmull-Rom curve only near the point, and the result is the whole curve's, to the bit. */
    @Test
    void aDragRecomputesCatmullRomOnlyNearThePointToTheBit() {
        double[][] zigzag = new double[14][];
        for (int i = 0; i < zigzag.length; i++) {
            zigzag[i] = new double[] {30 + 40 * i, i % 2 == 0 ? 200 : 400 + 3 * i};
        }
        clickAll(zigzag);
        keys("c");
        curves.points(Scheme.CATMULL_ROM);
        int made = curves.refinedPoints;
        curve.press(zigzag[7][0], zigzag[7][1]);
        curve.drag(zigzag[7][0] + 13, zigzag[7][1] - 31);
        zigzag[7] = new double[] {zigzag[7][0] + 13, zigzag[7][1] - 31};
        assertArrayEquals(CatmullRom.sample(zigzag, 8, 0.5), curves.points(Scheme.CATMULL_ROM));
        assertEquals(10 * 8 + 1, curves.refinedPoints - made, "points 2 to 12: ten edges, not thirteen");
    }

    @Test
    void sIsRefusedBeyondItsRangeAndAStepWhileHiddenSaysHowToSeeIt() {
        clickAll(CLICKS);
        keys("]");
        assertEquals("s = 0.75: press j to show the J-spline", curve.message());
        keys("j");
        assertEquals("", curve.message(), "a message clears on the next key");
        keys("[[[[[[[");
        assertEquals(-1, curve.settings().s());
        assertEquals("", curve.message());
        keys("[");
        assertEquals("s stays between -1 and 3", curve.message());
        assertEquals(-1, curve.settings().s());
        keys("]");
        assertEquals(-0.75, curve.settings().s());
        assertEquals("", curve.message());
    }

    @Test
    void gShowsTheGlobalPolynomialThroughAllThePoints() {
        clickAll(CLICKS);
        keys("g");
        assertTrue(curve.settings().shows(Scheme.GLOBAL));
        double[][] global = curves.points(Scheme.GLOBAL);
        int step = curves.step(Scheme.GLOBAL);
        for (int i = 0; i < CLICKS.length; i++) {
            assertArrayEquals(CLICKS[i], global[i * step], 1e-9, "through point " + i);
        }
        assertEquals(1 << 3, curves.step(Scheme.LECTURE));
        keys("G");
        assertFalse(curve.settings().shows(Scheme.GLOBAL), "G acts as g");
    }

    @Test
    void eachCurveIsComputedOnlyWhenWhatItDependsOnChanged() {
        clickAll(CLICKS);
        keys("jgc");
        curves.points(Scheme.LECTURE);
        curves.points(Scheme.J_SPLINE);
        curves.points(Scheme.GLOBAL);
        curves.points(Scheme.CATMULL_ROM);
        int catmullRom = curves.version(Scheme.CATMULL_ROM);
        int lecture = curves.version(Scheme.LECTURE);
        int jSpline = curves.version(Scheme.J_SPLINE);
        int global = curves.version(Scheme.GLOBAL);
        for (int frame = 0; frame < 3; frame++) {
            for (Scheme scheme : Scheme.values()) {
                curves.points(scheme);
            }
        }
        assertEquals(lecture, curves.version(Scheme.LECTURE), "frames without an edit cost nothing");
        assertEquals(jSpline, curves.version(Scheme.J_SPLINE));
        assertEquals(global, curves.version(Scheme.GLOBAL));
        assertEquals(catmullRom, curves.version(Scheme.CATMULL_ROM));
        keys("]");
        assertEquals(jSpline + 1, versionsAfterAFrame(Scheme.J_SPLINE), "s changes the J-spline");
        assertEquals(lecture, curves.version(Scheme.LECTURE), "but not the lecture's curve");
        assertEquals(global, curves.version(Scheme.GLOBAL));
        keys("u");
        assertEquals(lecture + 1, versionsAfterAFrame(Scheme.LECTURE), "the t-values change the lecture's curve");
        assertEquals(jSpline + 1, curves.version(Scheme.J_SPLINE), "not the J-spline");
        assertEquals(global, curves.version(Scheme.GLOBAL), "nor the global one, always chordal");
        assertEquals(catmullRom, curves.version(Scheme.CATMULL_ROM), "nor Catmull-Rom, always centripetal");
        keys("R");
        assertEquals(lecture + 2, versionsAfterAFrame(Scheme.LECTURE), "the level changes both subdivisions");
        assertEquals(jSpline + 2, curves.version(Scheme.J_SPLINE));
        assertEquals(global, curves.version(Scheme.GLOBAL), "but not the polynomial");
        assertEquals(catmullRom + 1, curves.version(Scheme.CATMULL_ROM), "and its points per edge");
        curve.press(CLICKS[2][0], CLICKS[2][1]);
        curve.drag(CLICKS[2][0] + 5, CLICKS[2][1]);
        assertEquals(global + 1, versionsAfterAFrame(Scheme.GLOBAL), "a moved point changes every curve");
        assertEquals(lecture + 3, curves.version(Scheme.LECTURE));
        assertEquals(jSpline + 3, curves.version(Scheme.J_SPLINE));
        assertEquals(catmullRom + 2, curves.version(Scheme.CATMULL_ROM));
    }

    private int versionsAfterAFrame(Scheme asked) {
        for (Scheme scheme : Scheme.values()) {
            curves.points(scheme);
        }
        return curves.version(asked);
    }

    @Test
    void aHiddenCurveIsNotComputed() {
        clickAll(CLICKS);
        curve.press(CLICKS[2][0], CLICKS[2][1]);
        curve.drag(300, 300);
        curve.release();
        curve.refined();
        assertEquals(0, curves.version(Scheme.J_SPLINE));
        assertEquals(0, curves.version(Scheme.GLOBAL));
        assertEquals(0, curves.version(Scheme.CATMULL_ROM));
        assertFalse(curves.comparing(Scheme.GLOBAL), "a hidden curve keeps no copy at a press");
        assertFalse(curves.comparing(Scheme.CATMULL_ROM));
    }

    @Test
    void theSwingOutOfTheAreaIsSaidTheFirstTimeAndClearsOnTheNextAction() {
        for (int i = 0; i < 8; i++) {
            curve.press(50 + 70 * i, i % 2 == 0 ? 150 : 450);
            curve.release();
        }
        assertEquals("", curve.message(), "hidden, the polynomial says nothing");
        keys("g");
        assertTrue(curves.globalLeaves());
        assertEquals(SubdivisionCurve.SWINGS, curve.message());
        assertEquals(SubdivisionCurve.SWINGS, curve.message(), "it stays until the next action");
        keys("R");
        assertEquals("", curve.message(), "and is said once, not again while the curve stays out");
        keys("gg");
        assertEquals(SubdivisionCurve.SWINGS, curve.message(), "shown again, it swings out again");
    }

    @Test
    void aPolynomialThatStayedInsideSaysSoWhenMorePointsTakeItOut() {
        clickAll(new double[][] {{100, 300}, {200, 310}, {300, 300}});
        keys("g");
        assertFalse(curves.globalLeaves());
        assertEquals("", curve.message());
        curve.press(200, 310);
        curve.drag(200, 100); // a parabola through three points: it stays between them
        assertEquals("", curve.message());
        curve.release();
        clickAll(new double[][] {{400, 500}, {420, 100}, {440, 500}, {460, 100}, {480, 500}});
        assertTrue(curves.globalLeaves());
        assertEquals(SubdivisionCurve.SWINGS, curve.message());
    }

    @Test
    void whileAPointIsHeldTheSubdivisionCurvesMoveOnlyNearItAndThePolynomialEverywhere() {
        double[][] zigzag = new double[12][];
        for (int i = 0; i < zigzag.length; i++) {
            zigzag[i] = new double[] {40 + 46 * i, i % 2 == 0 ? 200 : 400};
        }
        clickAll(zigzag);
        keys("jgc");
        curve.press(zigzag[6][0], zigzag[6][1]);
        curve.drag(zigzag[6][0], zigzag[6][1] + 30);
        for (Scheme scheme : Scheme.values()) {
            double[][] moved = curves.points(scheme);
            int step = curves.step(scheme);
            assertTrue(curves.comparing(scheme));
            assertTrue(curves.moved(scheme, 6 * step), scheme + " moves at the dragged point");
            assertTrue(curves.moved(scheme, 6 * step - step / 2), scheme + " moves beside it");
            boolean local = scheme != Scheme.GLOBAL;
            // four edges away the subdivisions are as they were: their rules reach 3 edges
            assertEquals(!local, curves.moved(scheme, step / 2), scheme + " half way along edge 0");
            assertEquals(!local, curves.moved(scheme, 10 * step + step / 2), scheme + " along edge 10");
            assertSame(moved, curves.points(scheme));
        }
        assertFalse(curves.moved(Scheme.GLOBAL, 0), "the polynomial still passes through the points held still");
        curve.release();
        assertFalse(curves.comparing(Scheme.GLOBAL));
        assertFalse(curves.moved(Scheme.GLOBAL, 6 * curves.step(Scheme.GLOBAL)), "let go, nothing is lit");
    }

    @Test
    void aCurveHiddenWhileAPointIsHeldLeavesNoPressTimeCopy() {
        clickAll(CLICKS);
        keys("jgc");
        curve.press(CLICKS[2][0], CLICKS[2][1]);
        curve.drag(CLICKS[2][0], CLICKS[2][1] + 40);
        assertTrue(curves.comparing(Scheme.J_SPLINE) && curves.comparing(Scheme.GLOBAL));
        assertTrue(curves.comparing(Scheme.CATMULL_ROM));
        keys("jgc");
        assertFalse(curves.comparing(Scheme.CATMULL_ROM), "hidden: its faded copy must not stay on the screen");
        assertFalse(curves.comparing(Scheme.J_SPLINE), "hidden: its faded copy must not stay on the screen");
        assertFalse(curves.comparing(Scheme.GLOBAL));
        assertTrue(curves.comparing(Scheme.LECTURE), "the curve still shown still shows what moved");
        keys("j");
        assertFalse(curves.comparing(Scheme.J_SPLINE), "shown again during the same hold: drawn whole, in full colour");
    }

    @Test
    void thePressTimeCurveIsKeptWhileTheCurveMoves() {
        clickAll(CLICKS);
        double[][] before = curve.refined().clone();
        curve.press(CLICKS[2][0], CLICKS[2][1]);
        curve.drag(CLICKS[2][0], CLICKS[2][1] + 40);
        double[][] atPress = curves.atPress(Scheme.LECTURE);
        assertEquals(before.length, atPress.length);
        for (int k = 0; k < before.length; k++) {
            assertArrayEquals(before[k], atPress[k], "sample " + k);
        }
        int presses = curves.pressVersion(Scheme.LECTURE);
        curve.release();
        curve.press(CLICKS[0][0], CLICKS[0][1]);
        assertEquals(presses + 1, curves.pressVersion(Scheme.LECTURE));
    }
}
