package lagrange.samples;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import lagrange.mode.Area;
import org.junit.jupiter.api.Test;

/**
 * The frame in the stage's free area 10..590 x 122..524: the labels' 46 pixels on the left, 4 on
 * the right; the error panel 30% of the 402 pixels' height (121) at the bottom, 22 pixels for the
 * x axis's labels above it.
 */
class SamplesFrameTest {

    private final SamplesFrame frame = new SamplesFrame(new Area(10, 122, 590, 524));

    @Test
    void thePanelsSides() {
        assertEquals(56, frame.left());
        assertEquals(586, frame.right());
        assertEquals(122, frame.top());
        assertEquals(381, frame.bottom());
        assertEquals(403, frame.errorTop());
        assertEquals(524, frame.errorBottom());
        assertEquals(531, frame.columns());
    }

    @Test
    void columnsCoverMinusOneToOneExactlyAtTheEndsAndTheMiddle() {
        assertEquals(-1, frame.x(0), 0);
        assertEquals(0, frame.x(265), 0);
        assertEquals(1, frame.x(530), 0);
        // x_c = -1 + 2c/530, from the nearer end: symmetric to the bit
        for (int c = 0; c <= 530; c++) {
            assertEquals(-1 + 2.0 * c / 530, frame.x(c), 1e-15);
            assertEquals(-frame.x(530 - c), frame.x(c), 0);
        }
    }

    @Test
    void xAndFsValuesMapToPixelsAndBack() {
        assertEquals(56, frame.pixelX(-1), 0);
        assertEquals(321, frame.pixelX(0), 0);
        assertEquals(586, frame.pixelX(1), 0);
        assertEquals(453.5, frame.pixelX(0.5), 0);
        // Runge's range -0.5..1.5 over 381..122: 259 pixels for 2 units
        assertEquals(381, frame.pixelY(SampledFunction.RUNGE, -0.5), 0);
        assertEquals(122, frame.pixelY(SampledFunction.RUNGE, 1.5), 0);
        assertEquals(381 - 129.5, frame.pixelY(SampledFunction.RUNGE, 0.5), 1e-12);
        assertEquals(1, frame.valueAt(SampledFunction.RUNGE, frame.pixelY(SampledFunction.RUNGE, 1)), 1e-15);
        assertEquals(-1, frame.valueAt(SampledFunction.EXP, 381), 0);
        assertEquals(3, frame.valueAt(SampledFunction.EXP, 122), 0);
    }

    @Test
    void aDraggedYStaysInThePanel() {
        assertEquals(122, frame.clampY(-50), 0);
        assertEquals(381, frame.clampY(400), 0);
        assertEquals(200.5, frame.clampY(200.5), 0);
    }

    /** 20 decades, 1e-16 to 1e4, over 524..403: 121/20 pixels a decade. */
    @Test
    void errorsOnTheLogScale() {
        assertEquals(524, frame.errorY(1e-16), 1e-9);
        assertEquals(524, frame.errorY(0), 0, "an exact zero at the bottom");
        assertEquals(524, frame.errorY(1e-300), 0);
        assertEquals(403, frame.errorY(1e4), 1e-9);
        assertEquals(524 - 16 * 121 / 20.0, frame.errorY(1), 1e-9);
        assertEquals(524 - 26 * 121 / 20.0, frame.errorY(1e10), 1e-9, "beyond the top, where the drawing clips it");
        assertEquals(282, frame.errorY(Double.POSITIVE_INFINITY), 0, "a panel's height above its top at most");
        assertEquals(282, frame.errorY(1e300), 0);
    }

    @Test
    void anAreaTooSmallIsRefused() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> new SamplesFrame(new Area(0, 0, 50, 300)));
        assertTrue(e.getMessage().contains("too small"), e.getMessage());
        new SamplesFrame(new Area(0, 0, 52, 300));
        assertThrows(IllegalArgumentException.class, () -> new SamplesFrame(new Area(0, 0, 51, 300)));
        assertThrows(IllegalArgumentException.class, () -> new SamplesFrame(new Area(0, 0, 300, 30)));
    }
}
