package lagrange.curve;

import static lagrange.curve.CurveFixtures.click;
import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import lagrange.mode.Area;
import org.junit.jupiter.api.Test;

/** The curve mode's points: added by clicks, grabbed and dragged within their area, deleted by keys, and the hint they end. */
class SubdivisionCurvePointsTest {

    private final SubdivisionCurve curve = new SubdivisionCurve(600, 600);

    @Test
    void startsEmptyAtThreeRoundsAndSaysWhatToDo() {
        assertEquals(0, curve.size());
        assertEquals(3, curve.levels());
        assertEquals(0, curve.refined().length);
        assertTrue(curve.message().startsWith("click"));
    }

    @Test
    void pressesOnEmptySpaceAppendPointsInOrder() {
        click(curve, 100, 100);
        click(curve, 300, 400);
        click(curve, 500, 150);
        assertEquals(3, curve.size());
        assertEquals(300, curve.x(1));
        assertEquals(400, curve.y(1));
        assertEquals((3 - 1) * 8 + 1, curve.refined().length);
        assertEquals("", curve.message());
    }

    @Test
    void aPressOnAPointThenADragMovesItInsteadOfAddingOne() {
        click(curve, 100, 100);
        click(curve, 300, 400);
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
        click(curve, 100, 100);
        curve.press(104, 97);
        curve.drag(104, -500);
        assertEquals(0, curve.y(0));
        curve.drag(104, 97);
        assertEquals(100, curve.x(0));
        assertEquals(100, curve.y(0), "the spot grabbed is under the mouse again");
    }

    @Test
    void spaceDeletesAllAndBackspaceTheLast() {
        click(curve, 100, 100);
        click(curve, 200, 100);
        click(curve, 300, 200);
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
    void aDoubleClickOnOneSpotAddsOnePoint() {
        click(curve, 100, 100);
        click(curve, 250, 300);
        click(curve, 400, 100);
        click(curve, 400, 100);
        click(curve, 500, 300);
        assertEquals(4, curve.size(), "the second click grabs the point the first one added");
    }

    @Test
    void aPointDraggedExactlyOntoItsNeighbourIsMergedAndTheCurveStaysFinite() {
        click(curve, 100, 100);
        click(curve, 250, 300);
        click(curve, 400, 100);
        click(curve, 500, 300);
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
    void aPressOnStackedPointsGrabsTheOneDrawnOnTop() {
        click(curve, 100, 100);
        click(curve, 300, 300);
        click(curve, 400, 100);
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
        click(curve, 100, 100);
        click(curve, 100 + SubdivisionCurve.GRAB_RADIUS, 100);
        assertEquals(1, curve.size(), "the rim is part of the disk");
        click(curve, 100, 100 + SubdivisionCurve.GRAB_RADIUS + 1);
        assertEquals(2, curve.size(), "a pixel beyond it adds a point");
    }

    @Test
    void withTwoPointsTheHintGoesAndTheModeSaysItsNameAndKeys() {
        click(curve, 100, 100);
        assertTrue(curve.message().startsWith("click"), "one point: the hint stays");
        click(curve, 200, 100);
        assertEquals("", curve.message());
        assertEquals("curve by subdivision", curve.name());
        assertEquals(2, curve.help().split("\n").length);
        for (String key : new String[] {"click:", "r / R:", "u:", "j:", "[ / ]:", "g:", "BACKSPACE:", "SPACE:"}) {
            assertTrue(curve.help().contains(key), key);
        }
    }
}
