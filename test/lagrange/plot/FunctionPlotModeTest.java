package lagrange.plot;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import lagrange.Neville.Method;
import lagrange.mode.Area;
import org.junit.jupiter.api.Test;

/** The function plot as a mode: how it starts, its name, area and help, the columns it needs. */
class FunctionPlotModeTest {

    private final FunctionPlot plot = new FunctionPlot(600, 600);

    @Test
    void startsWithTheLecturesFiveConstraintsAllInUse() {
        assertEquals(5, plot.count());
        assertEquals(5, plot.n());
        assertEquals(-1, plot.selected());
        assertEquals(Method.RECURSIVE, plot.method());
        double[] ts = {10, 100, 200, 400, 590};
        double[] ys = {500, 300, 200, 400, 300};
        for (int i = 0; i < 5; i++) {
            assertEquals(ts[i], plot.t(i));
            assertEquals(ys[i], plot.y(i));
        }
        assertEquals("", plot.message());
    }

    @Test
    void theHelpHasTwoShortLinesWithEveryKeyOfTheMode() {
        String[] lines = plot.help().split("\n");
        assertEquals(2, lines.length);
        for (String line : lines) {
            assertTrue(line.length() <= 95, line.length() + " characters: " + line);
        }
        for (String key : new String[] {"0-9", "r / i", ", / .", "at the mouse", "v:", "\u2190 / \u2192: t*", "\u2191 / \u2193: level", "e: explain", "t: hold t*"}) {
            assertTrue(plot.help().contains(key), key);
        }
        assertFalse(plot.help().contains("snap") || plot.help().contains("TAB"), "the header says those for every mode");
    }

    @Test
    void theModeIsNamedAndKeepsItsArea() {
        Area area = new Area(10, 94, 590, 524);
        assertEquals("function plot", plot.name());
        assertEquals(area, new FunctionPlot(600, area).area());
    }

    @Test
    void aPlotNeedsAColumnAndOneIsEnough() {
        org.junit.jupiter.api.Assertions.assertThrows(IllegalArgumentException.class,
                () -> new FunctionPlot(0, Area.window(600, 600)));
        assertEquals(1, new FunctionPlot(1, Area.window(600, 600)).curve().length);
    }
}
