package lagrange.mode;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class AreaTest {

    private static final Area AREA = new Area(10, 20, 110, 220);

    @Test
    void containsTheRectangleGrownBySlackBordersIncluded() {
        assertTrue(AREA.contains(10, 20, 0));
        assertTrue(AREA.contains(110, 220, 0));
        assertFalse(AREA.contains(9.5, 100, 0));
        assertFalse(AREA.contains(110.5, 100, 0));
        assertFalse(AREA.contains(50, 19.5, 0));
        assertFalse(AREA.contains(50, 220.5, 0));
        assertTrue(AREA.contains(5, 15, 5), "the slack grows every side");
        assertTrue(AREA.contains(115, 225, 5));
        assertFalse(AREA.contains(4.5, 100, 5));
        assertFalse(AREA.contains(50, 225.5, 5));
    }

    @Test
    void clampingPutsAPointOnTheNearestEdge() {
        assertEquals(10, AREA.clampX(-50));
        assertEquals(110, AREA.clampX(500));
        assertEquals(60, AREA.clampX(60));
        assertEquals(20, AREA.clampY(0));
        assertEquals(220, AREA.clampY(900));
        assertEquals(70, AREA.clampY(70));
    }

    @Test
    void aWindowIsItsPixelsAndAnAreaIsNeverEmptyOrInfinite() {
        assertEquals(new Area(0, 0, 599, 399), Area.window(600, 400));
        assertEquals(new Area(5, 5, 5, 5), new Area(5, 5, 5, 5), "one pixel is an area");
        assertThrows(IllegalArgumentException.class, () -> new Area(10, 0, 9, 10));
        assertThrows(IllegalArgumentException.class, () -> new Area(0, 10, 10, 9));
        assertThrows(IllegalArgumentException.class, () -> new Area(Double.NaN, 0, 10, 10));
        assertThrows(IllegalArgumentException.class, () -> new Area(0, Double.NEGATIVE_INFINITY, 10, 10));
        assertThrows(IllegalArgumentException.class, () -> new Area(0, 0, Double.POSITIVE_INFINITY, 10));
        assertThrows(IllegalArgumentException.class, () -> new Area(0, 0, 10, Double.NaN));
    }
}
