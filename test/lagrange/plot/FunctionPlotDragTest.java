package lagrange.plot;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import lagrange.mode.Area;
import org.junit.jupiter.api.Test;

/**
 * Pressing and dragging the function plot's points: the point grabbed follows the mouse, within the
 * window or the sketch's area, until the release or until another point is chosen; a point dragged
 * onto another's t hides the curve.
 */
class FunctionPlotDragTest {

    private final FunctionPlot plot = new FunctionPlot(600, 600);

    @Test
    void aPressSelectsTheNearestConstraintAndADragMovesItByTheMousesStep() {
        plot.press(395, 410);
        assertEquals(3, plot.selected());
        plot.drag(405, 400);
        plot.drag(425, 380);
        plot.release();
        assertEquals(430, plot.t(3));
        assertEquals(370, plot.y(3));
        assertEquals(370, plot.curve()[430], 0);
        // the other constraints stay
        assertEquals(200, plot.t(2));
    }

    @Test
    void aPointSelectedByKeyDuringADragIsNotDragged() {
        plot.press(200, 200);
        plot.key('0', 0, 0);
        plot.drag(250, 250);
        assertEquals(10, plot.t(0));
        assertEquals(200, plot.t(2));
    }

    @Test
    void aDragAfterTheReleaseMovesNothing() {
        plot.press(200, 200);
        plot.release();
        plot.drag(300, 300);
        assertEquals(200, plot.t(2));
        assertEquals(200, plot.y(2));
    }

    @Test
    void aPointPushedAgainstTheEdgeComesBackUnderTheMouse() {
        plot.press(102, 303);
        plot.drag(-400, 303);
        assertEquals(0, plot.t(1));
        plot.drag(102, 303);
        assertEquals(100, plot.t(1), "the spot grabbed is under the mouse again");
        assertEquals(300, plot.y(1));
    }

    @Test
    void aDragNeverTakesAConstraintOffTheWindow() {
        plot.press(10, 500);
        plot.drag(-500, 2000);
        assertEquals(0, plot.t(0));
        assertEquals(599, plot.y(0));
    }

    @Test
    void inAnAreaTheConstraintsStayInsideItAndTheCurveStillSpansEveryColumn() {
        FunctionPlot inArea = new FunctionPlot(600, new Area(10, 94, 590, 524));
        assertEquals(590, inArea.t(4), "the lecture's constraints fit the sketch's area");
        inArea.press(200, 200);
        inArea.drag(200, -300);
        assertEquals(94, inArea.y(2));
        assertEquals(600, inArea.curve().length);
    }

    @Test
    void aConstraintDraggedOntoAnothersTHidesTheCurveAndSaysWhyUntilTheyDiffer() {
        plot.press(200, 200);
        plot.drag(400, 200);
        assertNull(plot.curve());
        assertTrue(plot.message().contains("points 2 and 3 have the same t = 400"), plot.message());
        plot.drag(401, 200);
        assertNotNull(plot.curve());
        assertEquals("", plot.message());
    }

    @Test
    void aPointDraggedOffTheSketchsAreaStopsBesidePointZeroAndTheCurveStays() {
        FunctionPlot inArea = new FunctionPlot(600, new Area(10, 94, 590, 524));
        inArea.press(100, 300);
        inArea.drag(-300, 300);
        assertEquals(11, inArea.t(1));
        assertNotNull(inArea.curve());
        assertEquals("", inArea.message());
    }

    @Test
    void aPointAddedDuringADragIsNotDraggedNorIsTheOneHeld() {
        plot.press(200, 200);
        plot.key('.', 300, 123);
        assertEquals(5, plot.selected());
        plot.drag(250, 250);
        assertEquals(200, plot.t(2));
        assertEquals(300, plot.t(5));
    }
}
