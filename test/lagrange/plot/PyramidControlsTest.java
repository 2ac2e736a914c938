package lagrange.plot;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import lagrange.Neville;
import lagrange.mode.Mode.Arrow;
import org.junit.jupiter.api.Test;

/**
 * Driving the pyramid: v shows and hides it, the pointer and the left and right arrows move its
 * probe, up and down choose its level within what n allows, and drags still move the points.
 */
class PyramidControlsTest {

    private final FunctionPlot plot = new FunctionPlot(600, 600);
    private final Pyramid pyramid = plot.pyramid();

    @Test
    void vShowsAndHidesThePyramid() {
        assertFalse(pyramid.isShown());
        plot.key('v', 0, 0);
        assertTrue(pyramid.isShown());
        plot.key('v', 0, 0);
        assertFalse(pyramid.isShown());
    }

    @Test
    void theProbeFollowsThePointerAndStaysOnTheColumns() {
        plot.hover(123, 400);
        assertEquals(123, pyramid.probe());
        plot.hover(-50, 400);
        assertEquals(0, pyramid.probe());
        plot.hover(1000, 400);
        assertEquals(599, pyramid.probe());
    }

    @Test
    void leftAndRightStepTheProbeByOnePixel() {
        plot.key('v', 0, 0);
        plot.hover(300, 300);
        plot.arrow(Arrow.RIGHT);
        assertEquals(301, pyramid.probe());
        plot.arrow(Arrow.LEFT);
        plot.arrow(Arrow.LEFT);
        assertEquals(299, pyramid.probe());
        assertEquals("", plot.message());
    }

    @Test
    void withThePyramidHiddenTheArrowsMoveNothingAndSayWhy() {
        plot.hover(300, 300);
        plot.arrow(Arrow.RIGHT);
        plot.arrow(Arrow.UP);
        assertEquals(300, pyramid.probe());
        assertEquals(1, pyramid.level());
        assertTrue(plot.message().contains("press v"), plot.message());
    }

    @Test
    void upAndDownChooseTheLevelWithinOneToNMinusOne() {
        plot.key('v', 0, 0);
        assertEquals(1, pyramid.level(), "the lines through neighbours first");
        plot.arrow(Arrow.DOWN);
        assertEquals(1, pyramid.level());
        assertTrue(plot.message().contains("level 1 is the lowest"), plot.message());
        for (int k = 0; k < 3; k++) {
            plot.arrow(Arrow.UP);
        }
        assertEquals(4, pyramid.level());
        assertEquals("", plot.message());
        plot.arrow(Arrow.UP);
        assertEquals(4, pyramid.level());
        assertEquals("level 4 is the top: the polynomial through all 5 points", plot.message());
        plot.arrow(Arrow.DOWN);
        assertEquals(3, pyramid.level());
    }

    @Test
    void theLevelFollowsNDownAndComesBackWhenNGrows() {
        plot.key('v', 0, 0);
        plot.arrow(Arrow.UP);
        plot.arrow(Arrow.UP);
        plot.arrow(Arrow.UP);
        plot.key(',', 0, 0);
        assertEquals(3, pyramid.level(), "n = 4: at most level 3");
        plot.key(',', 0, 0);
        plot.key(',', 0, 0);
        assertEquals(1, pyramid.level());
        plot.key(',', 0, 0);
        assertEquals(0, pyramid.level(), "one point blends nothing");
        plot.arrow(Arrow.UP);
        assertTrue(plot.message().contains("one point blends nothing"), plot.message());
        for (int k = 0; k < 4; k++) {
            plot.key('.', 0, 0);
        }
        assertEquals(4, pyramid.level(), "the chosen level is kept for when n grows again");
        plot.key('.', 300, 300);
        assertEquals(4, pyramid.level(), "a new point does not move the level");
    }

    @Test
    void draggingWorksWithThePyramidShownAndItsValuesFollow() {
        plot.key('v', 0, 0);
        plot.hover(300, 300);
        plot.press(200, 200);
        plot.drag(260, 250);
        plot.release();
        assertEquals(260, plot.t(2));
        assertEquals(250, plot.y(2));
        assertEquals(300, pyramid.probe(), "a drag is no hover: the probe stays");
        double[] ts = {10, 100, 260, 400, 590};
        double[] ys = {500, 300, 250, 400, 300};
        assertEquals(Neville.iterative(ts, ys, 300), pyramid.atProbe().value(4, 0), 0);
    }

    @Test
    void theProbeStartsHalfwayAcrossTheColumns() {
        assertEquals(299, pyramid.probe(), "columns 0..599");
        assertEquals(3, new FunctionPlot(7, 600).pyramid().probe(), "columns 0..6");
    }
}
