package lagrange.curve;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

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
        keys("jg");
        curves.points(Scheme.LECTURE);
        curves.points(Scheme.J_SPLINE);
        curves.points(Scheme.GLOBAL);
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
        keys("]");
        assertEquals(jSpline + 1, versionsAfterAFrame(Scheme.J_SPLINE), "s changes the J-spline");
        assertEquals(lecture, curves.version(Scheme.LECTURE), "but not the lecture's curve");
        assertEquals(global, curves.version(Scheme.GLOBAL));
        keys("u");
        assertEquals(lecture + 1, versionsAfterAFrame(Scheme.LECTURE), "the t-values change the lecture's curve");
        assertEquals(jSpline + 1, curves.version(Scheme.J_SPLINE), "not the J-spline");
        assertEquals(global, curves.version(Scheme.GLOBAL), "nor the global one, always chordal");
        keys("R");
        assertEquals(lecture + 2, versionsAfterAFrame(Scheme.LECTURE), "the level changes both subdivisions");
        assertEquals(jSpline + 2, curves.version(Scheme.J_SPLINE));
        assertEquals(global, curves.version(Scheme.GLOBAL), "but not the polynomial");
        curve.press(CLICKS[2][0], CLICKS[2][1]);
        curve.drag(CLICKS[2][0] + 5, CLICKS[2][1]);
        assertEquals(global + 1, versionsAfterAFrame(Scheme.GLOBAL), "a moved point changes every curve");
        assertEquals(lecture + 3, curves.version(Scheme.LECTURE));
        assertEquals(jSpline + 3, curves.version(Scheme.J_SPLINE));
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
        assertFalse(curves.comparing(Scheme.GLOBAL), "a hidden curve keeps no copy at a press");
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
        keys("jg");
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
        keys("jg");
        curve.press(CLICKS[2][0], CLICKS[2][1]);
        curve.drag(CLICKS[2][0], CLICKS[2][1] + 40);
        assertTrue(curves.comparing(Scheme.J_SPLINE) && curves.comparing(Scheme.GLOBAL));
        keys("jg");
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
