package lagrange.curve;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import lagrange.Subdivision;
import lagrange.mode.Area;
import org.junit.jupiter.api.Test;

class SubdivisionCurveTest {

    private final SubdivisionCurve curve = new SubdivisionCurve(600, 600);

    private void click(double x, double y) {
        curve.press(x, y);
        curve.release();
    }

    @Test
    void startsEmptyAtThreeRoundsAndSaysWhatToDo() {
        assertEquals(0, curve.size());
        assertEquals(3, curve.levels());
        assertEquals(0, curve.refined().length);
        assertTrue(curve.message().startsWith("click"));
    }

    @Test
    void pressesOnEmptySpaceAppendPointsInOrder() {
        click(100, 100);
        click(300, 400);
        click(500, 150);
        assertEquals(3, curve.size());
        assertEquals(300, curve.x(1));
        assertEquals(400, curve.y(1));
        assertEquals((3 - 1) * 8 + 1, curve.refined().length);
        assertEquals("", curve.message());
    }

    @Test
    void aPressOnAPointThenADragMovesItInsteadOfAddingOne() {
        click(100, 100);
        click(300, 400);
        curve.press(305, 396);
        curve.drag(315, 386);
        curve.drag(325, 376);
        curve.release();
        assertEquals(2, curve.size());
        assertEquals(320, curve.x(1));
        assertEquals(380, curve.y(1));
        double[][] refined = curve.refined();
        assertArrayEquals(new double[] {320, 380}, refined[refined.length - 1], 0);
    }

    @Test
    void pointsStayInsideTheirArea() {
        SubdivisionCurve inArea = new SubdivisionCurve(new Area(10, 94, 590, 524));
        inArea.press(300, 20);
        inArea.release();
        assertEquals(0, inArea.size(), "a click on the header's text adds nothing");
        assertEquals(SubdivisionCurve.OUTSIDE, inArea.message());
        inArea.press(300, 88);
        inArea.release();
        inArea.press(5, 520);
        inArea.drag(-100, 700);
        assertEquals(94, inArea.y(0), "a click just above the area lands on its edge");
        assertEquals(10, inArea.x(1));
        assertEquals(524, inArea.y(1), "a drag stops at the area's edge");
    }

    @Test
    void aPointPushedAgainstTheEdgeComesBackUnderTheMouse() {
        click(100, 100);
        curve.press(104, 97);
        curve.drag(104, -500);
        assertEquals(0, curve.y(0));
        curve.drag(104, 97);
        assertEquals(100, curve.x(0));
        assertEquals(100, curve.y(0), "the spot grabbed is under the mouse again");
    }

    @Test
    void spaceDeletesAllAndBackspaceTheLast() {
        click(100, 100);
        click(200, 100);
        click(300, 200);
        curve.key('\b', 0, 0);
        assertEquals(2, curve.size());
        assertEquals(200, curve.x(1));
        curve.key(' ', 0, 0);
        assertEquals(0, curve.size());
        assertEquals(0, curve.refined().length);
        curve.key('\b', 0, 0);
        assertEquals("no point to remove", curve.message());
    }

    @Test
    void rAndRChangeTheRoundsWithinZeroAndTheMaximum() {
        click(100, 100);
        click(200, 300);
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
    void aDoubleClickOnOneSpotAddsOnePoint() {
        click(100, 100);
        click(250, 300);
        click(400, 100);
        click(400, 100);
        click(500, 300);
        assertEquals(4, curve.size(), "the second click grabs the point the first one added");
    }

    @Test
    void aPointDraggedExactlyOntoItsNeighbourIsMergedAndTheCurveStaysFinite() {
        click(100, 100);
        click(250, 300);
        click(400, 100);
        click(500, 300);
        curve.press(400, 100);
        curve.drag(250, 300);
        curve.release();
        assertEquals(4, curve.size());
        double[][] refined = curve.refined();
        assertEquals((3 - 1) * 8 + 1, refined.length, "three distinct points remain");
        for (double[] p : refined) {
            assertTrue(Double.isFinite(p[0]) && Double.isFinite(p[1]));
        }
    }

    @Test
    void theCurveIsRefinedAgainOnlyAfterAnEdit() {
        click(100, 100);
        click(200, 300);
        click(400, 250);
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
            click(20 + 19 * i, i % 2 == 0 ? 150 : 500);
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
            click(20 + 37 * i, i % 2 == 0 ? 150 : 500);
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

    @Test
    void aPressOnStackedPointsGrabsTheOneDrawnOnTop() {
        click(100, 100);
        click(300, 300);
        click(400, 100);
        // point 2 dragged onto point 0: the disks are drawn in order, so point 2's is on top
        curve.press(400, 100);
        curve.drag(104, 100);
        curve.release();
        curve.press(102, 100);
        curve.drag(200, 500);
        curve.release();
        assertEquals(100, curve.x(0), "point 0, underneath, stays");
        assertEquals(100, curve.y(0));
        assertEquals(202, curve.x(2), "point 2, on top, moves with the spot grabbed");
        assertEquals(500, curve.y(2));
    }

    @Test
    void aPressExactlyOnTheRimOfADiskGrabsIt() {
        click(100, 100);
        click(100 + SubdivisionCurve.GRAB_RADIUS, 100);
        assertEquals(1, curve.size(), "the rim is part of the disk");
        click(100, 100 + SubdivisionCurve.GRAB_RADIUS + 1);
        assertEquals(2, curve.size(), "a pixel beyond it adds a point");
    }

    @Test
    void withTwoPointsTheHintGoesAndTheModeSaysItsNameAndKeys() {
        click(100, 100);
        assertTrue(curve.message().startsWith("click"), "one point: the hint stays");
        click(200, 100);
        assertEquals("", curve.message());
        assertEquals("curve by subdivision", curve.name());
        assertEquals(2, curve.help().split("\n").length);
        for (String key : new String[] {"click:", "r / R:", "u:", "j:", "[ / ]:", "g:", "BACKSPACE:", "SPACE:"}) {
            assertTrue(curve.help().contains(key), key);
        }
    }
}
