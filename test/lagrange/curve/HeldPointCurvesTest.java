package lagrange.curve;

import static lagrange.curve.CurveFixtures.CLICKS;
import static lagrange.curve.CurveFixtures.clickAll;
import static lagrange.curve.CurveFixtures.keys;
import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

/** While a point is held: which parts of each scheme moved, and the press-time copies kept, and dropped for hidden curves. */
class HeldPointCurvesTest {

    private final SubdivisionCurve curve = new SubdivisionCurve(600, 600);
    private final Curves curves = curve.curves();

    @Test
    void whileAPointIsHeldTheSubdivisionCurvesMoveOnlyNearItAndThePolynomialEverywhere() {
        double[][] zigzag = new double[12][];
        for (int i = 0; i < zigzag.length; i++) {
            zigzag[i] = new double[] {40 + 46 * i, i % 2 == 0 ? 200 : 400};
        }
        clickAll(curve, zigzag);
        keys(curve, "jgc");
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
        clickAll(curve, CLICKS);
        keys(curve, "jgc");
        curve.press(CLICKS[2][0], CLICKS[2][1]);
        curve.drag(CLICKS[2][0], CLICKS[2][1] + 40);
        assertTrue(curves.comparing(Scheme.J_SPLINE) && curves.comparing(Scheme.GLOBAL));
        assertTrue(curves.comparing(Scheme.CATMULL_ROM));
        keys(curve, "jgc");
        assertFalse(curves.comparing(Scheme.CATMULL_ROM), "hidden: its faded copy must not stay on the screen");
        assertFalse(curves.comparing(Scheme.J_SPLINE), "hidden: its faded copy must not stay on the screen");
        assertFalse(curves.comparing(Scheme.GLOBAL));
        assertTrue(curves.comparing(Scheme.LECTURE), "the curve still shown still shows what moved");
        keys(curve, "j");
        assertFalse(curves.comparing(Scheme.J_SPLINE), "shown again during the same hold: drawn whole, in full colour");
    }

    @Test
    void thePressTimeCurveIsKeptWhileTheCurveMoves() {
        clickAll(curve, CLICKS);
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
