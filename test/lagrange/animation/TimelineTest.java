package lagrange.animation;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class TimelineTest {

    private static final Timeline LINE = new Timeline(40, 560, 488);

    @Test
    void timesStandInProportionBetweenTheEnds() {
        assertEquals(40, LINE.x(1, 1, 5));
        assertEquals(560, LINE.x(5, 1, 5));
        assertEquals(170, LINE.x(2, 1, 5), 1e-12, "a quarter of the way: 40 + 520 / 4");
        assertEquals(300, LINE.x(3, 3, 3), "one keyframe: the middle");
        assertEquals(2, LINE.timeAt(170, 1, 5), 1e-12);
        assertEquals(1, LINE.timeAt(0, 1, 5), "clamped to the first time");
        assertEquals(5, LINE.timeAt(600, 1, 5), "and to the last");
        assertEquals(3, LINE.timeAt(170, 3, 3));
    }

    @Test
    void aPressWithinItsReachLandsOnIt() {
        assertTrue(LINE.contains(300, 488));
        assertTrue(LINE.contains(40 - Timeline.REACH, 488 + Timeline.REACH));
        assertTrue(LINE.contains(560 + Timeline.REACH, 488 - Timeline.REACH));
        assertFalse(LINE.contains(300, 488 + Timeline.REACH + 1));
        assertFalse(LINE.contains(300, 488 - Timeline.REACH - 1));
        assertFalse(LINE.contains(40 - Timeline.REACH - 1, 488));
        assertFalse(LINE.contains(560 + Timeline.REACH + 1, 488));
    }

    @Test
    void theWindowsTimelineLiesAboveTheHelpAndRefusesBadNumbers() {
        assertEquals(new Timeline(Timeline.SIDE_MARGIN, 600 - Timeline.SIDE_MARGIN, 600 - Timeline.FROM_BOTTOM),
                Timeline.atBottom(600, 600));
        assertThrows(IllegalArgumentException.class, () -> new Timeline(10, 10, 0));
        assertThrows(IllegalArgumentException.class, () -> new Timeline(Double.NaN, 10, 0));
        assertThrows(IllegalArgumentException.class, () -> new Timeline(0, Double.POSITIVE_INFINITY, 0));
        assertThrows(IllegalArgumentException.class, () -> new Timeline(0, 10, Double.NaN));
    }
}
