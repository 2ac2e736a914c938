package lagrange.curve;

import static lagrange.curve.CurveFixtures.clickAll;
import static lagrange.curve.CurveFixtures.keys;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

/** The message that the global polynomial swings out of the area: said once when it does, cleared on the next action. */
class GlobalSwingMessageTest {

    private final SubdivisionCurve curve = new SubdivisionCurve(600, 600);
    private final Curves curves = curve.curves();

    @Test
    void theSwingOutOfTheAreaIsSaidTheFirstTimeAndClearsOnTheNextAction() {
        for (int i = 0; i < 8; i++) {
            curve.press(50 + 70 * i, i % 2 == 0 ? 150 : 450);
            curve.release();
        }
        assertEquals("", curve.message(), "hidden, the polynomial says nothing");
        keys(curve, "g");
        assertTrue(curves.globalLeaves());
        assertEquals(SubdivisionCurve.SWINGS, curve.message());
        assertEquals(SubdivisionCurve.SWINGS, curve.message(), "it stays until the next action");
        keys(curve, "R");
        assertEquals("", curve.message(), "and is said once, not again while the curve stays out");
        keys(curve, "gg");
        assertEquals(SubdivisionCurve.SWINGS, curve.message(), "shown again, it swings out again");
    }

    @Test
    void aPolynomialThatStayedInsideSaysSoWhenMorePointsTakeItOut() {
        clickAll(curve, new double[][] {{100, 300}, {200, 310}, {300, 300}});
        keys(curve, "g");
        assertFalse(curves.globalLeaves());
        assertEquals("", curve.message());
        curve.press(200, 310);
        curve.drag(200, 100); // a parabola through three points: it stays between them
        assertEquals("", curve.message());
        curve.release();
        clickAll(curve, new double[][] {{400, 500}, {420, 100}, {440, 500}, {460, 100}, {480, 500}});
        assertTrue(curves.globalLeaves());
        assertEquals(SubdivisionCurve.SWINGS, curve.message());
    }
}
