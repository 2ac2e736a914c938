package lagrange.plot;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import lagrange.Neville;
import lagrange.mode.Mode.Arrow;
import org.junit.jupiter.api.Test;

class PyramidTest {

    private static final double[] TS = {10, 100, 200, 400, 590};
    private static final double[] YS = {500, 300, 200, 400, 300};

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
    void theValuesAreNevillesTableauAtTheProbe() {
        plot.hover(250, 0);
        ProbeValues values = pyramid.atProbe();
        double[][] tableau = Neville.tableau(TS, YS, 250);
        assertEquals(5, values.n());
        assertEquals(250, values.t());
        for (int j = 0; j < 5; j++) {
            for (int i = 0; i + j < 5; i++) {
                assertEquals(tableau[j][i], values.value(j, i), 0, "entry " + j + ", " + i);
                assertEquals(tableau[j][i], values.tableau()[j][i], 0);
            }
        }
        assertEquals(5 - 2, values.tableau()[2].length);
        // the apex is the curve
        assertEquals(plot.curve()[250], values.value(4, 0), 0);
    }

    @Test
    void eachBlendWeightIsTheShareOfTheRunBeforeTheProbe() {
        plot.hover(300, 0);
        ProbeValues values = pyramid.atProbe();
        assertEquals((300.0 - 10) / (200 - 10), values.blend(2, 0), 0); // P012: 29/19
        assertEquals("29/19", values.blendText(2, 0));
        assertEquals(0.5, values.blend(1, 2), 0); // P23 halfway between 200 and 400
        assertEquals("1/2", values.blendText(1, 2));
        assertEquals("", values.blendText(0, 3), "the bottom row blends nothing");
        assertEquals("500", values.valueText(0, 0));
    }

    @Test
    void practiceProblemThreesWeightsAtTStar300() {
        useNodes(100, 200, 400, 500);
        plot.hover(300, 0);
        ProbeValues values = pyramid.atProbe();
        String[] expected = {"-1/6", "2/3", "2/3", "-1/6"};
        double[] exact = {-1.0 / 6, 2.0 / 3, 2.0 / 3, -1.0 / 6};
        for (int i = 0; i < 4; i++) {
            assertEquals(exact[i], values.weight(i), 1e-15);
            assertEquals(expected[i], values.weightFraction(i));
        }
        assertEquals(1, values.weightSum(), 1e-15);
    }

    @Test
    void practiceProblemFoursWeightsAtTStar300() {
        useNodes(150, 250, 350, 450);
        plot.hover(300, 0);
        ProbeValues values = pyramid.atProbe();
        String[] expected = {"-1/16", "9/16", "9/16", "-1/16"};
        for (int i = 0; i < 4; i++) {
            assertEquals(expected[i], values.weightFraction(i));
        }
        assertEquals("-0.0625", values.weightText(0));
        assertEquals("0.5625", values.weightText(1));
    }

    /** Four constraints in use, moved by drags (right to left, so none meets another) to these t. */
    private void useNodes(double... ts) {
        plot.key(',', 0, 0);
        for (int i = 3; i >= 0; i--) {
            plot.press(plot.t(i), plot.y(i));
            plot.drag(ts[i], plot.y(i));
            plot.release();
        }
        for (int i = 0; i < 4; i++) {
            assertEquals(ts[i], plot.t(i));
        }
    }

    @Test
    void eachRunsCurveIsItsPolynomialAtEveryColumn() {
        plot.key('v', 0, 0);
        for (int x = 0; x < 600; x += 53) {
            plot.hover(x, 0);
            for (int j = 0; j < 5; j++) {
                for (int i = 0; i + j < 5; i++) {
                    assertEquals(pyramid.atProbe().value(j, i), pyramid.curve(j, i)[x], 0,
                            "P" + i + ".." + (i + j) + " at " + x);
                }
            }
        }
    }

    @Test
    void nothingIsComputedAgainThatDidNotChange() {
        plot.hover(300, 0);
        for (int frame = 0; frame < 3; frame++) {
            pyramid.atProbe();
            pyramid.curve(2, 0);
            pyramid.curve(1, 1);
        }
        assertEquals(1, pyramid.computations(), "frames without a change: the values once");
        assertEquals(2, pyramid.samplings(), "levels 2 and 1, once each");
        plot.hover(301, 0);
        pyramid.atProbe();
        pyramid.curve(2, 0);
        assertEquals(2, pyramid.computations(), "a probe move: the values at t* again");
        assertEquals(2, pyramid.samplings(), "a probe move samples no curve");
        plot.press(200, 200);
        plot.drag(210, 200);
        pyramid.atProbe();
        pyramid.curve(2, 0);
        pyramid.curve(2, 1);
        assertEquals(3, pyramid.computations());
        assertEquals(3, pyramid.samplings(), "an edit: the level asked for is sampled again, once");
    }

    @Test
    void withTwoPointsOnOneTThereIsNoPyramid() {
        assertTrue(pyramid.hasPolynomial());
        plot.press(200, 200);
        plot.drag(400, 200);
        assertFalse(pyramid.hasPolynomial());
    }

    @Test
    void goldmansNamesWriteShortRunsWholeAndLongRunsByTheirEnds() {
        assertEquals("P3", Pyramid.name(0, 3));
        assertEquals("P01", Pyramid.name(1, 0));
        assertEquals("P12", Pyramid.name(1, 1));
        assertEquals("P012", Pyramid.name(2, 0));
        assertEquals("P0123", Pyramid.name(3, 0));
        assertEquals("P0..4", Pyramid.name(4, 0));
        assertEquals("P4..9", Pyramid.name(5, 4));
    }

    @Test
    void theProbeStartsHalfwayAcrossTheColumns() {
        assertEquals(299, pyramid.probe(), "columns 0..599");
        assertEquals(3, new FunctionPlot(7, 600).pyramid().probe(), "columns 0..6");
    }

    @Test
    void theBottomRowBlendsNothing() {
        plot.hover(300, 0);
        for (int i = 0; i < 5; i++) {
            assertTrue(Double.isNaN(pyramid.atProbe().blend(0, i)), "entry 0, " + i);
        }
    }

    @Test
    void theLastConstraintAtTZeroIsSampledLikeAnyOther() {
        plot.press(590, 300);
        plot.drag(0, 300);
        plot.release();
        assertEquals(0, plot.t(4));
        plot.hover(0, 0);
        assertEquals(300, pyramid.curve(1, 3)[0], 0);
        assertEquals(pyramid.atProbe().value(1, 2), pyramid.curve(1, 2)[0], 0);
    }
}
