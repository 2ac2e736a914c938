package lagrange.view.plot;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import lagrange.Neville;
import lagrange.mode.Mode.Arrow;
import lagrange.plot.FunctionPlot;
import lagrange.plot.Pyramid;
import lagrange.sketch.Pixels;
import lagrange.sketch.Sketch;
import lagrange.view.Header;
import lagrange.view.NumberedDisk;
import lagrange.view.Offscreen;
import lagrange.window.Layout;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import processing.core.PGraphics;
import processing.data.JSONArray;
import processing.data.JSONObject;

class PyramidViewTest {

    private static final double[] TS = {10, 100, 200, 400, 590};
    private static final double[] YS = {500, 300, 200, 400, 300};
    /** A curve's pixel is checked only where no other curve passes this close, nor a disk. */
    private static final double CLEARANCE = 4;

    /** The sketch's plot, with the pyramid shown at t* = 300 and level {@code level}. */
    private static FunctionPlot shown(int level) {
        FunctionPlot plot = new FunctionPlot(Layout.STAGE, Header.freeArea(Layout.STAGE, Layout.STAGE,
                NumberedDisk.DIAMETER / 2));
        plot.key('v', 0, 0);
        plot.hover(300, 300);
        for (int j = 1; j < level; j++) {
            plot.arrow(Arrow.UP);
        }
        assertEquals(level, plot.pyramid().level());
        return plot;
    }

    /** Each run is checked over the whole area: the panel is in the column, off the stage. */
    @ParameterizedTest
    @ValueSource(ints = {1, 2, 3})
    void theChosenLevelsCurvesPassThroughTheirPolynomialsPixelsInTheirShades(int level) {
        FunctionPlot plot = shown(level);
        Pyramid pyramid = plot.pyramid();
        int[] checked = new int[5];
        for (char selected : new char[] {'0', '2'}) {
            plot.key(selected, 0, 0);
            PGraphics g = Offscreen.render(new FunctionPlotView(plot, Offscreen.FONTS));
            double top = plot.area().top();
            double bottom = plot.area().bottom();
            for (int i = 0; i + level < 5; i++) {
                double[] run = pyramid.curve(level, i);
                for (int x = 2; x < 598; x++) {
                    if (run[x] > top && run[x] < bottom && clear(plot, level, i, x, run[x])) {
                        assertTrue(Offscreen.near(g, x, (int) Math.round(run[x]), 1, PyramidCurves.shade(i)),
                                Pyramid.name(level, i) + " at column " + x);
                        checked[i]++;
                    }
                }
            }
        }
        for (int i = 0; i + level < 5; i++) {
            assertTrue(checked[i] > 10, "too few clear pixels to check run " + i + ": " + checked[i]);
        }
    }

    private static float panelBottom(FunctionPlot plot) {
        return (float) plot.area().bottom() + NumberedDisk.DIAMETER / 2;
    }

    /**
     * Whether run i's pixel at column x can be seen: far from what is drawn over it (the later
     * runs of its level, the polynomial, the disks, the probe and its dots). Far means
     * {@link #CLEARANCE} pixels across the curves, which is more than that upright where they are steep.
     */
    private static boolean clear(FunctionPlot plot, int level, int run, int x, double y) {
        Pyramid pyramid = plot.pyramid();
        double[] samples = pyramid.curve(level, run);
        double slope = (samples[x + 1] - samples[x - 1]) / 2;
        double upright = CLEARANCE * Math.sqrt(1 + slope * slope);
        if (Math.abs(x - pyramid.probe()) < 2 * CLEARANCE || Math.abs(plot.curve()[x] - y) < upright) {
            return false;
        }
        // the "t* = ..." label's opaque box, 16 px high, at the top of the probe
        if (y < plot.area().top() + 20 && Math.abs(x - pyramid.probe()) < 40) {
            return false;
        }
        for (int i = run + 1; i + level < 5; i++) {
            if (Math.abs(pyramid.curve(level, i)[x] - y) < upright) {
                return false;
            }
        }
        for (int i = 0; i < plot.n(); i++) {
            if (Math.hypot(plot.t(i) - x, plot.y(i) - y) < NumberedDisk.DIAMETER) {
                return false;
            }
        }
        return true;
    }

    @Test
    void theApexsDotSitsOnTheCurveAtTheProbe() {
        FunctionPlot plot = shown(2);
        PGraphics with = Offscreen.render(new FunctionPlotView(plot, Offscreen.FONTS));
        plot.key('v', 0, 0);
        PGraphics without = Offscreen.render(new FunctionPlotView(plot, Offscreen.FONTS));
        int x = 300;
        int y = (int) Math.round(Neville.iterative(TS, YS, x));
        int red = FunctionPlotView.RECURSIVE_COLOUR;
        int reach = (int) (PyramidCurves.APEX_DOT / 2) - 2;
        int[][] around = {{-reach, 0}, {reach, 0}, {0, -reach}, {0, reach}};
        int withDot = 0;
        int curveOnly = 0;
        for (int[] d : around) {
            withDot += Pixels.close(Offscreen.pixel(with, x + d[0], y + d[1]), red, Pixels.LOSSLESS_TOLERANCE) ? 1 : 0;
            curveOnly += Pixels.close(Offscreen.pixel(without, x + d[0], y + d[1]), red, Pixels.LOSSLESS_TOLERANCE)
                    ? 1 : 0;
        }
        assertEquals(4, withDot, "a red disk around P(t*)");
        assertTrue(curveOnly < 4, "the curve alone does not fill it");
        assertTrue(Offscreen.near(with, x, y - reach - 3, 1, 0xFF000000), "with a black rim");
    }

    @Test
    void theProbeIsAVerticalLineAtTStar() {
        FunctionPlot plot = shown(1);
        plot.arrow(Arrow.RIGHT);
        PGraphics g = Offscreen.render(new FunctionPlotView(plot, Offscreen.FONTS));
        // between the curves, below the "t* = " label
        for (int y = (int) plot.area().top() + 16; y < plot.area().top() + 76; y += 10) {
            assertTrue(Pixels.close(Offscreen.pixel(g, 301, y), PyramidCurves.PROBE_COLOUR, Pixels.LOSSLESS_TOLERANCE),
                    "probe at y = " + y);
            assertTrue(Pixels.close(Offscreen.pixel(g, 305, y), 0xFFFFFFFF, 0), "only one column wide, at " + y);
        }
    }

    @Test
    void theSnapshotHoldsProbeLevelTableauAndWeightsWhenShown() {
        FunctionPlot plot = shown(2);
        plot.arrow(Arrow.LEFT);
        JSONObject json = JSONObject.parse(new FunctionPlotView(plot, Offscreen.FONTS).snapshot().toString());
        assertEquals(299, json.getDouble("probe"));
        assertEquals(2, json.getInt("level"));
        double[][] tableau = Neville.tableau(TS, YS, 299);
        JSONArray rows = json.getJSONArray("tableau");
        assertEquals(5, rows.size());
        for (int j = 0; j < 5; j++) {
            assertEquals(5 - j, rows.getJSONArray(j).size());
            for (int i = 0; i + j < 5; i++) {
                assertEquals(tableau[j][i], rows.getJSONArray(j).getDouble(i), 0);
            }
        }
        double[] weights = Neville.weights(TS, 299);
        for (int i = 0; i < 5; i++) {
            assertEquals(weights[i], json.getJSONArray("weights").getDouble(i), 0);
        }
    }

    @Test
    void theSnapshotHasNoPyramidWhenHiddenAndNoSelectionWhenNone() {
        FunctionPlot plot = new FunctionPlot(Layout.STAGE, Layout.STAGE);
        JSONObject json = JSONObject.parse(new FunctionPlotView(plot, Offscreen.FONTS).snapshot().toString());
        for (String key : new String[] {"probe", "level", "tableau", "weights", "selected"}) {
            assertFalse(json.hasKey(key), key);
        }
        plot.key('3', 0, 0);
        assertEquals(3, JSONObject.parse(new FunctionPlotView(plot, Offscreen.FONTS).snapshot().toString()).getInt("selected"));
    }

    @Test
    void withTwoPointsOnOneTTheProbeStaysAndNothingElseIsDrawnOrWritten() {
        FunctionPlot plot = shown(1);
        plot.press(200, 200);
        plot.drag(400, 200);
        FunctionPlotView view = new FunctionPlotView(plot, Offscreen.FONTS);
        PGraphics g = Offscreen.render(view);
        assertTrue(Pixels.close(Offscreen.pixel(g, 300, (int) plot.area().top() + 30), PyramidCurves.PROBE_COLOUR, Pixels.LOSSLESS_TOLERANCE));
        assertNull(plot.curve());
        assertFalse(JSONObject.parse(view.snapshot().toString()).hasKey("tableau"));
        assertEquals(300, JSONObject.parse(view.snapshot().toString()).getDouble("probe"));
    }
}
