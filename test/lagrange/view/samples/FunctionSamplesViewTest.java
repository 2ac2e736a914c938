package lagrange.view.samples;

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
import lagrange.sketch.Pixels;
import lagrange.sketch.Sketch;
import lagrange.view.NumberedDisk;
import lagrange.view.Offscreen;
import lagrange.view.Opener;
import lagrange.view.OpenerTest;
import lagrange.view.plot.FunctionPlotView;
import lagrange.window.Layout;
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
        for (int x = 0; x < Layout.STAGE; x += 3) {
            for (int y : new int[] {frame.top() - 3, (frame.bottom() + frame.errorTop()) / 2, frame.errorBottom() + 3}) {
                assertFalse(Pixels.close(Offscreen.pixel(g, x, y), colour, 40), "P's colour outside the panels at " + x + ", " + y);
            }
        }
    }

    /** A dragged sample is pulled down by its line from f; the held one ringed. */
    @Test
    void aDraggedSampleIsJoinedToFAndRinged() {
        FunctionSamples samples = mode(SampledFunction.RUNGE, NodeSet.CHEBYSHEV, 11);
        SamplesFrame frame = samples.frame();
        double x = frame.pixelX(samples.polynomial().node(5));
        double y = frame.pixelY(SampledFunction.RUNGE, samples.polynomial().datum(5));
        samples.press(x, y);
        samples.drag(x, y + 60);
        PGraphics g = Offscreen.render(new FunctionSamplesView(samples, Offscreen.FONTS));
        assertTrue(Offscreen.near(g, (int) Math.round(x), (int) Math.round(y + 60) - 10, 1, NumberedDisk.SELECTED_COLOUR));
        assertTrue(Offscreen.near(g, (int) Math.round(x), (int) Math.round(y + 30), 1, FunctionSamplesView.AXIS_COLOUR));
    }

    /** Recursive draws red, as in the function plot. */
    @Test
    void theRecursivePolynomialIsRed() {
        FunctionSamples samples = mode(SampledFunction.SIN, NodeSet.EQUISPACED, 6);
        samples.key('r', 0, 0);
        FunctionSamplesView view = new FunctionSamplesView(samples, Offscreen.FONTS);
        PGraphics g = Offscreen.render(view);
        int k = samples.frame().columns() / 3;
        double y = samples.frame().pixelY(SampledFunction.SIN, samples.polynomial().curve()[k]);
        assertTrue(Offscreen.near(g, samples.frame().left() + k, (int) Math.round(y), 2, FunctionPlotView.RECURSIVE_COLOUR));
        assertEquals(FunctionPlotView.RECURSIVE_COLOUR, view.statusColour());
    }

    /**
     * The polynomial of 40 equispaced nodes swings to about 1e10 near the ends: outside its panel
     * nothing of its colour is drawn, in the gap between the panels and below (clipped, not wrapped).
     */
    @Test
    void swingsBeyondThePanelsAreClipped() {
        FunctionSamples samples = mode(SampledFunction.RUNGE, NodeSet.EQUISPACED, 40);
        assertTrue(samples.polynomial().maxError() > 1e4, "the case must leave both panels: " + samples.polynomial().maxError());
        PGraphics g = Offscreen.render(new FunctionSamplesView(samples, Offscreen.FONTS));
        SamplesFrame frame = samples.frame();
        for (int x = frame.left(); x <= frame.right(); x++) {
            for (int y = frame.bottom() + 2; y < frame.errorTop() - 1; y += 2) {
                assertFalse(Pixels.close(Offscreen.pixel(g, x, y), FunctionPlotView.ITERATIVE_COLOUR, 40), x + ", " + y);
            }
            for (int y = frame.errorBottom() + 2; y < Layout.STAGE; y += 3) {
                assertFalse(Pixels.close(Offscreen.pixel(g, x, y), FunctionPlotView.ITERATIVE_COLOUR, 40), x + ", " + y);
            }
        }
        assertTrue(samples.status().startsWith("Runge, 40 equispaced nodes: max error "), samples.status());
    }

    /** The snapshot holds what the issue names, and opens again to the very same JSON, offsets included. */
    @Test
    void theSnapshotHoldsTheStateAndOpensAgainToTheSameJson() throws java.io.IOException {
        OpenerTest saved = new OpenerTest();
        FunctionSamples samples = saved.samples;
        samples.key('c', 0, 0);
        samples.key('f', 0, 0);
        SamplesFrame frame = samples.frame();
        double x = frame.pixelX(samples.polynomial().node(2));
        double y = frame.pixelY(samples.function(), samples.polynomial().datum(2));
        samples.press(x, y);
        samples.drag(x, y - 25);
        samples.release();
        JSONObject json = JSONObject.parse(saved.views.get(3).snapshot().toString());
        assertEquals("function samples", json.getString("mode"));
        assertEquals("abs", json.getString("function"));
        assertEquals("chebyshev", json.getString("nodes"));
        assertEquals(11, json.getInt("n"));
        assertEquals("iterative", json.getString("method"));
        assertEquals(11, json.getJSONArray("offsets").size());
        assertEquals(samples.offset(2), json.getJSONArray("offsets").getDouble(2), 0);
        assertEquals(0, json.getJSONArray("offsets").getDouble(3), 0);
        assertEquals(samples.polynomial().maxError(), json.getDouble("maxError"), 0);
        assertEquals(samples.polynomial().lebesgue(), json.getDouble("lebesgue"), 0);
        java.nio.file.Path file = java.nio.file.Files.createTempFile("lagrange-samples-", ".json");
        try {
            java.nio.file.Files.writeString(file, json.toString());
            OpenerTest reopened = new OpenerTest();
            Opener.Opened opened = new Opener(file.getParent().resolve("none").toFile(),
                    file.getParent().resolve("none").toFile(), reopened.views).open(file.toFile());
            assertEquals(3, opened.view(), opened.message());
            assertEquals(saved.views.get(3).snapshot().toString(), reopened.views.get(3).snapshot().toString());
        } finally {
            java.nio.file.Files.delete(file);
        }
        assertFalse(new FunctionSamplesView(mode(SampledFunction.RUNGE, NodeSet.EQUISPACED, 11), Offscreen.FONTS)
                .snapshot().has("offsets"), "no offsets when no sample is dragged");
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
