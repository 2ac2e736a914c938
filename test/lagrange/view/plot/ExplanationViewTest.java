package lagrange.view.plot;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import lagrange.Neville;
import lagrange.files.Json;
import lagrange.plot.Explanation;
import lagrange.plot.FunctionPlot;
import lagrange.sketch.Pixels;
import lagrange.sketch.Sketch;
import lagrange.view.Header;
import lagrange.view.NumberedDisk;
import lagrange.view.Offscreen;
import lagrange.window.Layout;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;
import processing.core.PGraphics;
import processing.data.JSONObject;

/** Offscreen renders of the plot's explanations ('e'): the key idea's curves in their colours, the panels in their rectangles. */
class ExplanationViewTest {

    /** The lecture's first three points, with n = 3. */
    private static FunctionPlot threePoints(String keys) {
        FunctionPlot plot = new FunctionPlot(Layout.STAGE, Header.freeArea(Layout.STAGE, Layout.STAGE, NumberedDisk.DIAMETER / 2));
        plot.key(',', 0, 0);
        plot.key(',', 0, 0);
        plot.hover(300, 300);
        for (char key : keys.toCharArray()) {
            plot.key(key, 0, 0);
        }
        return plot;
    }

    private static double line(double t, double t0, double y0, double t1, double y1) {
        return y0 + (t - t0) / (t1 - t0) * (y1 - y0);
    }

    /**
     * G through (10, 500) and (100, 300), B through (100, 300) and (200, 200), R the parabola through
     * all three: each colour where its curve passes, away from the others, the disks and the panel.
     */
    @ParameterizedTest
    @EnumSource(Neville.Method.class)
    void theKeyIdeasCurvesAreGreenBlueAndRedWhereTheyPass(Neville.Method method) {
        FunctionPlot plot = threePoints(method == Neville.Method.RECURSIVE ? "re" : "ie");
        assertEquals(Explanation.KEY_IDEA, plot.explanations().shown());
        PGraphics g = Offscreen.render(new FunctionPlotView(plot, Offscreen.FONTS));
        double[] ts = {10, 100, 200};
        double[] ys = {500, 300, 200};
        int checked = 0;
        for (int x = 20; x < 580; x += 10) {
            double gy = line(x, 10, 500, 100, 300);
            double by = line(x, 100, 300, 200, 200);
            double ry = Neville.iterative(ts, ys, x);
            checked += check(g, plot, x, gy, KeyIdeaCurves.G_COLOUR, by, ry);
            checked += check(g, plot, x, by, KeyIdeaCurves.B_COLOUR, gy, ry);
            checked += check(g, plot, x, ry, KeyIdeaCurves.R_COLOUR, gy, by);
        }
        assertTrue(checked > 30, "enough places to check: " + checked);
    }

    /** Checks the colour at (x, y) when it lies in the drawing area, off the disks and the two other curves. */
    private static int check(PGraphics g, FunctionPlot plot, int x, double y, int colour, double other1, double other2) {
        int py = (int) Math.round(y);
        double top = plot.area().top() - NumberedDisk.DIAMETER / 2.0;
        double bottom = plot.area().bottom() + NumberedDisk.DIAMETER / 2.0;
        boolean underPanel = false; // the panel is in the column, off the stage
        boolean nearDisk = false;
        for (int i = 0; i < plot.n(); i++) {
            nearDisk |= Math.hypot(plot.t(i) - x, plot.y(i) - py) < NumberedDisk.DIAMETER;
        }
        Offscreen.on(g).textFont(Offscreen.FONTS.text);
        float[] label = KeyIdeaCurves.labelBox(Offscreen.on(g), plot.explanations().keyIdea(), 300, (float) top, (float) bottom);
        boolean underLabel = x > label[0] - 3 && x < label[0] + label[2] + 3 && py > label[1] - 3 && py < label[1] + label[3] + 3;
        if (py < top + 20 || py > bottom - 20 || underPanel || underLabel || nearDisk || Math.abs(x - 300) < 12
                || Math.abs(other1 - y) < 8 || Math.abs(other2 - y) < 8) {
            return 0;
        }
        assertTrue(Offscreen.near(g, x, py, 1, colour), Integer.toHexString(colour) + " at column " + x);
        return 1;
    }

    @Test
    void withOtherThanThreePointsTheKeyIdeaDrawsNoCurvesAndSaysWhy() {
        FunctionPlot plot = new FunctionPlot(Layout.STAGE, Layout.STAGE);
        plot.key('e', 0, 0);
        assertTrue(plot.message().contains("three points"), plot.message());
        PGraphics g = Offscreen.render(new FunctionPlotView(plot, Offscreen.FONTS));
        assertFalse(anyPixel(g, KeyIdeaCurves.B_COLOUR), "no B(t) with five points");
    }

    @Test
    void offDrawsNoPanelAndNoKeyIdea() {
        FunctionPlot plot = threePoints("eeeee");
        assertEquals(Explanation.OFF, plot.explanations().shown());
        assertNull(ExplanationOverlay.panel(plot, Offscreen.FONTS));
        PGraphics g = Offscreen.render(new FunctionPlotView(plot, Offscreen.FONTS));
        assertFalse(anyPixel(g, KeyIdeaCurves.B_COLOUR));
        assertFalse(anyPixel(g, ExplanationPanel.CODE_COLOUR));
    }

    /** Each panel draws inside the rectangle it is given, whatever its place and width, and nothing outside. */
    @ParameterizedTest
    @EnumSource(value = Explanation.class, names = {"KEY_IDEA", "UNIQUENESS", "RECURSIVE", "ITERATIVE"})
    void eachPanelDrawsInsideTheRectangleItIsGiven(Explanation explanation) {
        FunctionPlot plot = threePoints("");
        plot.explanations();
        while (plot.explanations().shown() != explanation) {
            plot.key('e', 0, 0);
        }
        ExplanationPanel panel = (ExplanationPanel) ExplanationOverlay.panel(plot, Offscreen.FONTS);
        PGraphics g = Offscreen.canvas();
        g.beginDraw();
        g.background(255);
        float x = 350;
        float y = 120;
        float w = 230;
        float h = panel.height(Offscreen.on(g), w);
        assertTrue(h > 3 * ExplanationPanel.LINE && y + h < Layout.STAGE, "room for its lines: " + h);
        assertTrue(panel.height(Offscreen.on(g), w) >= panel.height(Offscreen.on(g), 580), "narrower, the text wraps to more lines");
        panel.draw(Offscreen.on(g), x, y, w, h);
        g.endDraw();
        g.loadPixels();
        int inside = 0;
        for (int py = 0; py < Layout.STAGE; py++) {
            for (int px = 0; px < Layout.STAGE; px++) {
                boolean white = Offscreen.pixel(g, px, py) == 0xFFFFFFFF;
                boolean in = px >= x && px < x + w && py >= y && py < y + h;
                assertTrue(white || in, "drawn outside the rectangle at (" + px + ", " + py + ")");
                inside += in && Pixels.close(Offscreen.pixel(g, px, py), 0xFF000000, 60) ? 1 : 0;
            }
        }
        assertTrue(inside > 100, "text inside: " + inside);
        if (explanation == Explanation.RECURSIVE || explanation == Explanation.ITERATIVE) {
            assertTrue(anyPixel(g, ExplanationPanel.CODE_COLOUR), "the lecture's code in its colour");
        }
    }

    private static boolean anyPixel(PGraphics g, int colour) {
        for (int y = 0; y < g.height; y++) {
            for (int x = 0; x < g.width; x++) {
                if (Pixels.close(Offscreen.pixel(g, x, y), colour, Pixels.LOSSLESS_TOLERANCE)) {
                    return true;
                }
            }
        }
        return false;
    }

    /** The snapshot names the explanation shown, and none when off. */
    @Test
    void theSnapshotSaysWhichExplanationIsShown() {
        FunctionPlot plot = threePoints("");
        FunctionPlotView view = new FunctionPlotView(plot, Offscreen.FONTS);
        assertFalse(JSONObject.parse(view.snapshot().toString()).hasKey("explain"));
        String[] expected = {"key idea", "uniqueness", "recursive", "iterative"};
        for (String label : expected) {
            plot.key('e', 0, 0);
            assertEquals(label, JSONObject.parse(view.snapshot().toString()).getString("explain"));
        }
        plot.key('E', 0, 0);
        assertFalse(JSONObject.parse(view.snapshot().toString()).hasKey("explain"), "E acts as e: off again");
    }

    /** Snapped, read back and restored: the same explanation, and the same JSON again. */
    @Test
    void theExplanationComesBackFromItsSnapshot() throws lagrange.files.ReadProblem {
        FunctionPlot plot = threePoints("eee");
        lagrange.files.JsonObject json = new FunctionPlotView(plot, Offscreen.FONTS).snapshot();
        lagrange.files.Snapshot.Plot read = (lagrange.files.Snapshot.Plot) lagrange.files.SnapshotReader.read(
                Json.parse(json.toString()));
        FunctionPlot reopened = threePoints("");
        assertEquals("", reopened.restore(read.state()));
        assertEquals(Explanation.RECURSIVE, reopened.explanations().shown());
        assertEquals(json.toString(), new FunctionPlotView(reopened, Offscreen.FONTS).snapshot().toString());
    }
}
