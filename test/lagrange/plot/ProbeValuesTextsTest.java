package lagrange.plot;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.Random;
import lagrange.mode.Mode.Arrow;
import org.junit.jupiter.api.Test;

/**
 * The pyramid's texts are kept from one computation to the next where their numbers stayed, and
 * are then exactly the texts formatting afresh gives: through drags up, down and sideways,
 * probe moves and a point fewer, every text is checked against ShortNumbers of its number, so a
 * text kept past a change of its number fails.
 */
class ProbeValuesTextsTest {

    /** FrameBenchmark's plot: 10 constraints at t = 50, 150, ..., the pyramid at t* = 300. */
    private static FunctionPlot tenConstraints() {
        FunctionPlot plot = new FunctionPlot(600, 600);
        for (int t = 50; plot.count() < FunctionPlot.MAX_CONSTRAINTS; t += 100) {
            plot.key('.', t, 250);
        }
        plot.key('v', 0, 0);
        plot.hover(300, 300);
        plot.key('t', 0, 0);
        return plot;
    }

    /** Every text of the values against its number formatted now. */
    private static void assertFresh(ProbeValues values, String when) {
        int n = values.n();
        for (int j = 0; j < n; j++) {
            for (int i = 0; i + j < n; i++) {
                assertEquals(ShortNumbers.decimal(values.value(j, i)), values.valueText(j, i), when + ": P " + j + ", " + i);
                assertEquals(j == 0 ? "" : ShortNumbers.fractionOrDecimal(values.blend(j, i)), values.blendText(j, i),
                        when + ": s " + j + ", " + i);
            }
        }
        for (int i = 0; i < n; i++) {
            assertEquals(ShortNumbers.decimal(values.weight(i)), values.weightText(i), when + ": w" + i);
            assertEquals(ShortNumbers.fraction(values.weight(i)), values.weightFraction(i), when + ": w" + i);
        }
    }

    @Test
    void draggingAPointUpOrDownWritesOnlyTheEntriesThatBlendIt() {
        FunctionPlot plot = tenConstraints();
        plot.press(plot.t(4), plot.y(4));
        plot.drag(plot.t(4), plot.y(4) + 3);
        ProbeValues values = plot.pyramid().atProbe();
        plot.drag(plot.t(4), plot.y(4) + 2);
        values = plot.pyramid().atProbe();
        assertFresh(values, "dragged down");
        int point = 4;
        int blending = 0;
        for (int j = 0; j < 10; j++) {
            for (int i = 0; i + j < 10; i++) {
                boolean blendsIt = i <= point && point <= i + j;
                blending += blendsIt ? 1 : 0;
                assertEquals(!blendsIt, values.valueKept(j, i), "P " + j + ", " + i);
                assertEquals(true, j == 0 || values.blendKept(j, i), "t* and the nodes stayed: every s is kept");
            }
        }
        assertEquals(30, blending);
        assertEquals(blending, values.textsWritten(), "the 30 values that blend point 4, nothing else");
        assertEquals(true, values.weightsKept());
    }

    @Test
    void everyTextIsFormattedAfreshThroughRandomDragsAndProbeMoves() {
        FunctionPlot plot = tenConstraints();
        Random random = new Random(26);
        for (int step = 0; step < 300; step++) {
            int point = random.nextInt(plot.n());
            plot.press(plot.t(point), plot.y(point));
            for (int move = 0; move < 3; move++) {
                // up and down mostly, sometimes sideways, by a pixel or a few: texts that stay, texts that change
                double dt = random.nextInt(4) == 0 ? random.nextInt(5) - 2 : 0;
                plot.drag(plot.t(point) + dt, plot.y(point) + random.nextInt(7) - 3);
                assertFresh(plot.pyramid().atProbe(), "step " + step + ", point " + point);
            }
            plot.release();
            if (random.nextInt(10) == 0) {
                plot.arrow(random.nextBoolean() ? Arrow.LEFT : Arrow.RIGHT);
                assertFresh(plot.pyramid().atProbe(), "step " + step + ", probe moved");
            }
        }
        plot.key(',', 0, 0);
        assertEquals(9, plot.pyramid().atProbe().n());
        assertFresh(plot.pyramid().atProbe(), "a point fewer");
    }

    @Test
    void aProbeMoveWritesTheBlendsAndWeightsAgain() {
        FunctionPlot plot = tenConstraints();
        ProbeValues values = plot.pyramid().atProbe();
        plot.arrow(Arrow.RIGHT);
        values = plot.pyramid().atProbe();
        assertFresh(values, "probe moved");
        assertEquals(false, values.weightsKept());
        assertEquals(false, values.blendKept(1, 2));
        assertEquals(false, values.valueKept(1, 2));
        assertEquals(true, values.nodeKept(2));
    }
}
