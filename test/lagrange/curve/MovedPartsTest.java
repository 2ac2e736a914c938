package lagrange.curve;

import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.assertArrayEquals;

import org.junit.jupiter.api.Test;

class MovedPartsTest {

    private final MovedParts parts = new MovedParts();

    private static double[][] curve(double... ys) {
        double[][] curve = new double[ys.length][];
        for (int k = 0; k < ys.length; k++) {
            curve[k] = new double[] {10 * k, ys[k]};
        }
        return curve;
    }

    @Test
    void onlySamplesFartherThanTheThresholdFromTheirPlaceAtThePressHaveMoved() {
        double[][] pressed = curve(0, 0, 0, 0);
        parts.press(pressed);
        assertTrue(parts.holding());
        assertFalse(parts.moved(0), "nothing moved before a comparison");
        double[][] exactly = curve(0, MovedParts.MOVED, 0, 0);
        parts.compare(exactly);
        assertFalse(parts.moved(1), "exactly the threshold is no move");
        double below = MovedParts.MOVED / 2;
        double above = MovedParts.MOVED * 2;
        parts.compare(curve(0, below, -above, above));
        assertFalse(parts.moved(0));
        assertFalse(parts.moved(1), "half the threshold is no move");
        assertTrue(parts.moved(2), "down counts as up");
        assertTrue(parts.moved(3));
        // sideways counts too
        double[][] sideways = curve(0, 0, 0, 0);
        sideways[1][0] += above;
        parts.compare(sideways);
        assertTrue(parts.moved(1));
        assertFalse(parts.moved(2), "a new comparison forgets the last");
    }

    @Test
    void thePressTimeCurveIsACopyAndTheReleaseEndsTheComparison() {
        double[][] pressed = curve(1, 2, 3);
        parts.press(pressed);
        pressed[1][1] = 99;
        assertArrayEquals(new double[] {10, 2}, parts.atPress()[1], "a copy, not the curve itself");
        double[][] kept = parts.atPress();
        parts.press(curve(4, 5, 6));
        assertSame(kept, parts.atPress(), "a press of as many samples reuses the copy");
        parts.compare(curve(4, 50, 6));
        assertTrue(parts.moved(1));
        parts.release();
        assertFalse(parts.holding());
        assertFalse(parts.moved(1), "nothing is lit once the point is let go");
    }

    @Test
    void aCurveOfAnotherLengthMovedEverywhere() {
        parts.press(curve(0, 0, 0));
        parts.compare(curve(0, 0, 0, 0, 0));
        for (int k = 0; k < 5; k++) {
            assertTrue(parts.moved(k), "sample " + k);
        }
        parts.compare(curve(0));
        assertTrue(parts.moved(0));
        parts.compare(curve(0, 0, 0));
        assertFalse(parts.moved(0), "as long again: compared sample by sample");
    }

    @Test
    void pressesAreCounted() {
        parts.press(curve(0, 0));
        parts.press(curve(0, 0, 0));
        assertTrue(parts.presses() == 2);
        assertTrue(parts.atPress().length == 3, "a press of another length copies anew");
    }
}
