package lagrange.curve;

import static lagrange.curve.CurveFixtures.click;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import lagrange.Subdivision;
import org.junit.jupiter.api.Test;

/** The curve mode's rounds: r and R change them, and the curve is refined again only after an edit, where it moved. */
class SubdivisionCurveRefinementTest {

    private final SubdivisionCurve curve = new SubdivisionCurve(600, 600);

    @Test
    void rAndRChangeTheRoundsWithinZeroAndTheMaximum() {
        click(curve, 100, 100);
        click(curve, 200, 300);
        curve.key('R', 0, 0);
        assertEquals(4, curve.levels());
        assertEquals(17, curve.refined().length);
        curve.key('S', 0, 0);
        assertEquals(5, curve.levels());
        for (int k = 0; k < 10; k++) {
            curve.key('r', 0, 0);
        }
        assertEquals(0, curve.levels());
        assertTrue(curve.message().contains("stays between 0 and 8"), curve.message());
        assertEquals(2, curve.refined().length);
        curve.key('s', 0, 0);
        assertEquals(0, curve.levels());
        for (int k = 0; k < 20; k++) {
            curve.key('R', 0, 0);
        }
        assertEquals(Subdivision.MAX_LEVELS, curve.levels());
    }

    @Test
    void theCurveIsRefinedAgainOnlyAfterAnEdit() {
        click(curve, 100, 100);
        click(curve, 200, 300);
        click(curve, 400, 250);
        // each click's press refines once: it keeps the curve as it is, to show what a drag moves
        int afterClicks = curve.curves().computations;
        assertEquals(3, afterClicks);
        for (int frame = 0; frame < 5; frame++) {
            curve.refined();
        }
        assertEquals(afterClicks, curve.curves().computations, "frames without an edit cost nothing");
        curve.press(400, 250);
        curve.refined();
        assertEquals(afterClicks, curve.curves().computations, "grabbing a point changes nothing");
        curve.drag(410, 250);
        curve.drag(420, 250);
        curve.refined();
        assertEquals(afterClicks + 1, curve.curves().computations, "two drags in one frame: one refinement");
        curve.key('R', 0, 0);
        curve.refined();
        assertEquals(afterClicks + 2, curve.curves().computations);
    }

    @Test
    void aDragRefinesOnlyThePartOfEachCurveNearThePoint() {
        for (int i = 0; i < 30; i++) {
            click(curve, 20 + 19 * i, i % 2 == 0 ? 150 : 500);
        }
        curve.key('R', 0, 0);
        curve.key('j', 0, 0);
        curve.refined();
        curve.curves().points(Scheme.J_SPLINE);
        int spacing = 1 << curve.levels();
        curve.press(curve.x(15), curve.y(15));
        int before = curve.curves().refinedPoints;
        curve.drag(curve.x(15), curve.y(15) + 40);
        curve.refined();
        curve.curves().points(Scheme.J_SPLINE);
        int part = 2 * (LocalRefinement.REACH + LocalRefinement.MARGIN) * spacing + 1;
        assertEquals(before + 2 * part, curve.curves().refinedPoints, "points 10 to 20 of each curve, not all 30");
        curve.release();
        curve.press(curve.x(3), curve.y(3));
        curve.drag(curve.x(3), curve.y(3) + 40);
        curve.key('u', 0, 0); // other t-values: all of the lecture's curve is new
        before = curve.curves().refinedPoints;
        curve.refined();
        assertEquals(before + 29 * spacing + 1, curve.curves().refinedPoints, "the whole curve");
    }

    @Test
    void aCurveNotComputedWhileTwoPointsWereDraggedIsComputedWhole() {
        for (int i = 0; i < 16; i++) {
            click(curve, 20 + 37 * i, i % 2 == 0 ? 150 : 500);
        }
        curve.key('j', 0, 0);
        curve.curves().points(Scheme.J_SPLINE);
        curve.key('j', 0, 0); // hidden: drags no longer bring it up to date
        for (int dragged : new int[] {3, 12}) {
            curve.press(curve.x(dragged), curve.y(dragged));
            curve.drag(curve.x(dragged) + 15, curve.y(dragged) - 30);
            curve.release();
        }
        curve.key('j', 0, 0);
        double[][] clicked = new double[curve.size()][];
        for (int i = 0; i < clicked.length; i++) {
            clicked[i] = new double[] {curve.x(i), curve.y(i)};
        }
        assertTrue(java.util.Arrays.deepEquals(Subdivision.jSpline(clicked, curve.levels(), curve.settings().s()),
                curve.curves().points(Scheme.J_SPLINE)), "both points' parts are new");
    }
}
