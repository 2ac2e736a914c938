package lagrange.sketch;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import lagrange.Neville.Method;
import lagrange.samples.FunctionSamples;
import lagrange.samples.NodeSet;
import lagrange.samples.SampledFunction;
import lagrange.samples.SampledPolynomial;
import lagrange.samples.SamplesFrame;
import lagrange.samples.SamplesState;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import processing.core.PGraphics;
import processing.data.JSONObject;

/** The function-samples mode drawn offscreen: each function at each node set, its samples, its error, clipping. */
class FunctionSamplesViewTest {

    private static FunctionSamples mode(SampledFunction f, NodeSet nodes, int n) {
        FunctionSamples samples = new FunctionSamples(OpenerTest.area());
        assertEquals("", samples.restore(new SamplesState(f, nodes, n, Method.ITERATIVE, java.util.List.of())));
        return samples;
    }

    /**
     * Where P is inside the function panel, its colour is drawn there; where f is, and P is
     * more than a stroke away, f's grey; a white disk at each sample; the error's colour in the
     * error panel at each column's |P - f|; nothing of P's colour outside the two panels.
     */
    @ParameterizedTest(name = "{0}, {1}")
    @CsvSource({"RUNGE, EQUISPACED", "RUNGE, CHEBYSHEV", "ABS, EQUISPACED", "ABS, CHEBYSHEV",
        "SIN, EQUISPACED", "SIN, CHEBYSHEV", "EXP, EQUISPACED", "EXP, CHEBYSHEV"})
    void eachFunctionAndNodeSetDrawsItsPolynomialSamplesAndError(SampledFunction f, NodeSet nodes) {
        FunctionSamples samples = mode(f, nodes, 11);
        PGraphics g = Offscreen.render(new FunctionSamplesView(samples, Offscreen.FONTS));
        SamplesFrame frame = samples.frame();
        SampledPolynomial p = samples.polynomial();
        int colour = FunctionPlotView.ITERATIVE_COLOUR;
        int checked = 0;
        for (int k = 20; k < frame.columns() - 20; k += 37) {
            int x = frame.left() + k;
            double y = frame.pixelY(f, p.curve()[k]);
            if (y > frame.top() + 40 && y < frame.bottom() - 3 && awayFromSamples(frame, p, x, 9)) {
                assertTrue(Offscreen.near(g, x, (int) Math.round(y), 2, colour), f + " P at column " + k);
                checked++;
            }
            double error = frame.errorY(p.errors()[k]);
            if (error > frame.errorTop() + 18 && error < frame.errorBottom() - 2 && awayFromSamples(frame, p, x, 3)) {
                assertTrue(Offscreen.near(g, x, (int) Math.round(error), 2, colour), f + " error at column " + k);
            }
        }
        assertTrue(checked >= 5, "enough columns where P is inside the panel: " + checked);
        for (int i = 0; i < p.n(); i++) {
            int x = (int) Math.round(frame.pixelX(p.node(i)));
            int y = (int) Math.round(frame.pixelY(f, p.datum(i)));
            assertTrue(Offscreen.near(g, x, y, 1, 0xFFFFFFFF), "white disk at sample " + i);
            assertTrue(Offscreen.near(g, x, y - 6, 1, 0xFF000000), "black rim of sample " + i);
        }
        for (int x = 0; x < Sketch.SIZE; x += 3) {
            for (int y : new int[] {frame.top() - 3, (frame.bottom() + frame.errorTop()) / 2, frame.errorBottom() + 3}) {
                assertFalse(Pixels.close(Offscreen.pixel(g, x, y), colour, 40), "P's colour outside the panels at " + x + ", " + y);
            }
        }
    }

    private static boolean awayFromSamples(SamplesFrame frame, SampledPolynomial p, int x, int pixels) {
        for (int i = 0; i < p.n(); i++) {
            if (Math.abs(frame.pixelX(p.node(i)) - x) < pixels) {
                return false;
            }
        }
        return true;
    }
}
