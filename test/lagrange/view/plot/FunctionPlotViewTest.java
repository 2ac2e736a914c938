package lagrange.view.plot;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import lagrange.Neville;
import lagrange.plot.FunctionPlot;
import lagrange.sketch.Pixels;
import lagrange.sketch.Sketch;
import lagrange.view.NumberedDisk;
import lagrange.view.Offscreen;
import lagrange.window.Layout;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;
import processing.core.PGraphics;
import processing.data.JSONObject;

class FunctionPlotViewTest {

    private static final double[] TS = {10, 100, 200, 400, 590};
    private static final double[] YS = {500, 300, 200, 400, 300};

    @ParameterizedTest
    @EnumSource(Neville.Method.class)
    void theCurveHasTheMethodsColourWherePolynomialPasses(Neville.Method method) {
        FunctionPlot plot = new FunctionPlot(Layout.STAGE, Layout.STAGE);
        plot.key(method == Neville.Method.RECURSIVE ? 'r' : 'i', 0, 0);
        PGraphics g = Offscreen.render(new FunctionPlotView(plot, Offscreen.FONTS));
        int colour = FunctionPlotView.colour(method);
        int other = FunctionPlotView.colour(method == Neville.Method.RECURSIVE
                ? Neville.Method.ITERATIVE : Neville.Method.RECURSIVE);
        for (int x = 30; x < 580; x += 50) {
            int y = (int) Math.round(Neville.iterative(TS, YS, x));
            if (Math.abs(x - 200) > 15 && Math.abs(x - 400) > 15 && Math.abs(x - 100) > 15) {
                assertTrue(Offscreen.near(g, x, y, 1, colour), "curve at column " + x);
                assertFalse(Offscreen.near(g, x, y, 1, other), "other method's colour at " + x);
            }
        }
        // far from the polynomial, the window stays white
        assertTrue(Pixels.close(Offscreen.pixel(g, 300, 500), 0xFFFFFFFF, 0));
    }

    @Test
    void aWhiteDiskWithABlackRimStandsAtEachConstraint() {
        PGraphics g = Offscreen.render(new FunctionPlotView(new FunctionPlot(Layout.STAGE, Layout.STAGE), Offscreen.FONTS));
        for (int i = 0; i < TS.length; i++) {
            int t = (int) TS[i];
            int y = (int) YS[i];
            // inside the disk, beside the digit, white: the curve is drawn beneath the disks
            assertTrue(Pixels.close(Offscreen.pixel(g, Math.min(t + 6, 599), y + 4), 0xFFFFFFFF, 10), "disk " + i);
            // its rim, diameter 20
            assertTrue(Offscreen.near(g, t, y - 10, 1, 0xFF000000), "rim of disk " + i);
        }
    }

    @Test
    void theSelectedConstraintIsRingedAndTheOthersAreNot() {
        FunctionPlot plot = new FunctionPlot(Layout.STAGE, Layout.STAGE);
        plot.key('2', 0, 0);
        PGraphics g = Offscreen.render(new FunctionPlotView(plot, Offscreen.FONTS));
        assertTrue(Offscreen.near(g, 200, 200 - 15, 1, NumberedDisk.SELECTED_COLOUR));
        assertFalse(Offscreen.near(g, 400, 400 - 15, 2, NumberedDisk.SELECTED_COLOUR));
    }

    @Test
    void curvesFarOutsideTheWindowDrawWithoutArtefacts() {
        FunctionPlot plot = new FunctionPlot(Layout.STAGE, Layout.STAGE);
        // ten points in a zig-zag: the polynomial swings to around 1e9 pixels near the ends
        for (int k = 0; k < 5; k++) {
            plot.key('.', 250 + 10 * k, k % 2 == 0 ? 0 : 599);
        }
        double[] curve = plot.curve();
        double largest = 0;
        for (double y : curve) {
            largest = Math.max(largest, Math.abs(y));
        }
        assertTrue(largest > 1e6, "the case must reach far outside the window: " + largest);
        PGraphics g = Offscreen.render(new FunctionPlotView(plot, Offscreen.FONTS));
        // where the polynomial is far away, nothing of its colour is drawn in the column
        for (int x = 0; x < 600; x++) {
            if (curve[x] < -600 && x > 0 && curve[x - 1] < -600 && x < 599 && curve[x + 1] < -600) {
                for (int y = 100; y < 600; y += 7) {
                    assertFalse(Pixels.close(Offscreen.pixel(g, x, y), FunctionPlotView.RECURSIVE_COLOUR, 40),
                            "stray curve pixel at " + x + ", " + y);
                }
            }
        }
    }

    @Test
    void theSnapshotHoldsModeConstraintsNAndMethod() {
        FunctionPlot plot = new FunctionPlot(Layout.STAGE, Layout.STAGE);
        plot.key(',', 0, 0);
        plot.key('i', 0, 0);
        JSONObject json = JSONObject.parse(new FunctionPlotView(plot, Offscreen.FONTS).snapshot().toString());
        assertEquals("function plot", json.getString("mode"));
        assertEquals(4, json.getInt("n"));
        assertEquals("iterative", json.getString("method"));
        assertEquals(5, json.getJSONArray("constraints").size());
        assertEquals(590, json.getJSONArray("constraints").getJSONObject(4).getDouble("t"));
        assertEquals(300, json.getJSONArray("constraints").getJSONObject(4).getDouble("y"));
    }
}
