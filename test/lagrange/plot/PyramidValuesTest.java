package lagrange.plot;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import lagrange.Neville;
import org.junit.jupiter.api.Test;

/**
 * The pyramid's values at the probe: Neville's tableau, the blends and the Lagrange weights
 * (the lecture's practice problems), as numbers and as text, and the runs' names.
 */
class PyramidValuesTest {

    private static final double[] TS = {10, 100, 200, 400, 590};
    private static final double[] YS = {500, 300, 200, 400, 300};

    private final FunctionPlot plot = new FunctionPlot(600, 600);
    private final Pyramid pyramid = plot.pyramid();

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
    void theBottomRowBlendsNothing() {
        plot.hover(300, 0);
        for (int i = 0; i < 5; i++) {
            assertTrue(Double.isNaN(pyramid.atProbe().blend(0, i)), "entry 0, " + i);
        }
    }
}
