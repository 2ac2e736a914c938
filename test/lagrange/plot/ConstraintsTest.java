package lagrange.plot;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;

import lagrange.mode.Area;
import org.junit.jupiter.api.Test;

class ConstraintsTest {

    /** The sketch's area: point 0 of the lecture sits on its left edge, point 4 on its right. */
    private static final Area SKETCH = new Area(10, 94, 590, 524);

    private final Constraints constraints = new Constraints(SKETCH,
            new double[] {10, 100, 200, 400, 590}, new double[] {500, 300, 200, 400, 300});

    @Test
    void aPointPushedAgainstAnEdgeStopsBesideThePointAlreadyThere() {
        constraints.move(1, -400, 300);
        assertEquals(11, constraints.t(1), "one pixel short of point 0 at the left edge");
        assertEquals("", constraints.sharedT(), "so the curve stays");
        constraints.move(3, 2000, 400);
        assertEquals(589, constraints.t(3));
        constraints.move(2, -50, 200);
        assertEquals(12, constraints.t(2), "past every point already pinned there");
    }

    @Test
    void aPointMovedOntoAnothersTInsideTheAreaStaysThere() {
        constraints.move(2, 400, 200);
        assertEquals(400, constraints.t(2));
        assertEquals("no curve: points 2 and 3 have the same t = 400; drag one aside", constraints.sharedT());
    }

    @Test
    void aPointPinnedAloneStaysOnTheEdge() {
        constraints.move(0, -400, 500);
        assertEquals(10, constraints.t(0));
    }

    @Test
    void aPressOnStackedPointsGetsTheOneDrawnOnTop() {
        constraints.move(3, 200, 200);
        assertEquals(3, constraints.nearest(200, 200), "3 is drawn after 2, on top of it");
        constraints.move(0, 200, 200);
        assertEquals(3, constraints.nearest(200, 200));
    }

    @Test
    void aHiddenPointIsNeverNearest() {
        constraints.use(4);
        assertEquals(3, constraints.nearest(590, 300), "point 4 is hidden");
    }

    @Test
    void aHiddenPointSharingATGivesNoMessage() {
        constraints.move(4, 400, 300);
        assertNotEquals("", constraints.sharedT());
        constraints.use(4);
        assertEquals("", constraints.sharedT(), "the polynomial goes through points 0..3 only");
    }

    @Test
    void everyChangeCountsAsAnEdit() {
        int before = constraints.edits();
        constraints.move(1, 120, 300);
        constraints.use(3);
        constraints.append(300, 300);
        assertEquals(before + 3, constraints.edits());
    }

    @Test
    void wholePixelsAreWrittenWithoutADecimal() {
        assertEquals("400", Constraints.format(400));
        assertEquals("400.5", Constraints.format(400.5));
        assertEquals("-3", Constraints.format(-3));
    }
}
