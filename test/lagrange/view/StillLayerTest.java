package lagrange.view;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.function.Consumer;
import lagrange.mode.Mode.Arrow;
import lagrange.plot.FunctionPlot;
import lagrange.view.plot.FunctionPlotView;
import lagrange.window.Layout;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import processing.awt.PGraphicsJava2D;

/**
 * The layers that keep a frame's still parts (the header and the pyramid's runs away from a
 * held point on the stage, the tinted cells in the pyramid's panel) never show anything stale:
 * after any change while a point is held, the next frame is the frame a fresh window draws.
 */
class StillLayerTest {

    private static final double[] TS = {10, 100, 200, 400, 590};
    private static final double[] YS = {500, 300, 200, 400, 300};

    /** The sketch's plot through TS, YS with the pyramid at t* = 300, level 2, point 2 held. */
    private static FunctionPlot held() {
        FunctionPlot plot = new FunctionPlot(Layout.STAGE, Header.freeArea(Layout.STAGE, Layout.STAGE,
                NumberedDisk.DIAMETER / 2));
        plot.key('v', 0, 0);
        plot.hover(300, 300);
        plot.arrow(Arrow.UP);
        plot.press(plot.t(2), plot.y(2));
        plot.drag(plot.t(2), plot.y(2) + 7);
        return plot;
    }

    /** A canvas of the window's size, with the window's smoothing. */
    private static PGraphicsJava2D canvas(int width, int height) {
        PGraphicsJava2D g = new PGraphicsJava2D();
        g.setParent(Offscreen.APPLET);
        g.setPrimary(false);
        g.smooth(4);
        g.setSize(width, height);
        return g;
    }

    /** One frame by {@code frame}, laid out for the content as the window lays it out; its pixels. */
    private static int[] draw(Frame frame, PGraphicsJava2D g, View view) {
        Frame.Content content = new Frame.Content(view, 0, 3, "", java.util.List.of());
        g.beginDraw();
        frame.draw(Offscreen.on(g), frame.layout(Offscreen.on(g), content), content);
        g.endDraw();
        g.loadPixels();
        return g.pixels.clone();
    }

    private static Frame frame() {
        return new Frame(Offscreen.HEADER, Offscreen.FONTS);
    }

    /**
     * A change while the point is held, then a frame by the window's Frame and its view, which
     * drew before the change (and so hold layers drawn before it), against a fresh Frame and view.
     */
    @ParameterizedTest
    @ValueSource(strings = {"drag", "level", "method", "probe", "select", "fewer", "hold t*"})
    void aFrameAfterAChangeWhileHeldIsTheFrameAFreshWindowDraws(String change) {
        for (int[] size : new int[][] {{1920, 1080}, {600, 600}}) {
            FunctionPlot plot = held();
            FunctionPlotView view = new FunctionPlotView(plot, Offscreen.FONTS);
            Frame frame = frame();
            PGraphicsJava2D g = canvas(size[0], size[1]);
            draw(frame, g, view);
            draw(frame, g, view); // the layers are drawn, and copied
            changes(change).accept(plot);
            int[] kept = draw(frame, g, view);
            int[] fresh = draw(frame(), canvas(size[0], size[1]), new FunctionPlotView(plot, Offscreen.FONTS));
            assertArrayEquals(fresh, kept, change + " at " + size[0] + " x " + size[1]);
        }
    }

    private static Consumer<FunctionPlot> changes(String change) {
        return switch (change) {
            case "drag" -> plot -> plot.drag(plot.t(2) + 30, plot.y(2) - 60);
            case "level" -> plot -> plot.arrow(Arrow.UP);
            case "method" -> plot -> plot.key('i', 0, 0);
            case "probe" -> plot -> plot.hover(150, 300);
            case "select" -> plot -> plot.key('3', 0, 0);
            case "fewer" -> plot -> plot.key(',', 0, 0);
            case "hold t*" -> plot -> plot.key('t', 0, 0);
            default -> throw new IllegalArgumentException(change);
        };
    }

    /**
     * The status line is in the stage's layer while a point is held: after 'i' it is written in
     * the iterative method's green, and no longer in the recursive red.
     */
    @Test
    void theHeadersStatusLineTakesTheNewMethodsColourWhileAPointIsHeld() {
        FunctionPlot plot = held();
        FunctionPlotView view = new FunctionPlotView(plot, Offscreen.FONTS);
        Frame frame = frame();
        PGraphicsJava2D g = canvas(1920, 1080);
        draw(frame, g, view);
        assertTrue(statusPixels(g, FunctionPlotView.RECURSIVE_COLOUR) > 20);
        assertEquals(0, statusPixels(g, FunctionPlotView.ITERATIVE_COLOUR));
        plot.key('i', 0, 0);
        draw(frame, g, view);
        assertEquals(0, statusPixels(g, FunctionPlotView.RECURSIVE_COLOUR));
        assertTrue(statusPixels(g, FunctionPlotView.ITERATIVE_COLOUR) > 20);
    }

    /** Pixels of the header's top band (the status lines are its last) in this colour. */
    private static int statusPixels(PGraphicsJava2D g, int colour) {
        Layout layout = Offscreen.layout(new FunctionPlotView(held(), Offscreen.FONTS), g.width, g.height);
        int count = 0;
        int bottom = (int) (layout.stageY() + Header.TOP_BAND * layout.scale());
        int right = (int) (layout.stageX() + Layout.STAGE * layout.scale());
        for (int y = (int) layout.stageY(); y < bottom; y++) {
            for (int x = (int) layout.stageX(); x < right; x++) {
                if (g.pixels[y * g.width + x] == colour) {
                    count++;
                }
            }
        }
        return count;
    }

    /** With a point held the stage's layer is in use: the frame is not drawn the old way by chance. */
    @Test
    void aHeldPointWithThePyramidHasAStillPartAndNoneWithoutAPoint() {
        FunctionPlot plot = held();
        FunctionPlotView view = new FunctionPlotView(plot, Offscreen.FONTS);
        assertTrue(view.stillKey() != null);
        plot.key('v', 0, 0);
        assertEquals(null, view.stillKey());
    }

    /** A layer's key is kept as it was: an array the model refills in place still differs from it. */
    @Test
    void aKeysArrayRefilledInPlaceDrawsTheLayerAgain() {
        StillLayer layer = new StillLayer();
        PGraphicsJava2D g = canvas(40, 40);
        double[] samples = {1, 2};
        int[] draws = new int[1];
        Consumer<lagrange.draw.Canvas> still = layer2 -> draws[0]++;
        g.beginDraw();
        assertTrue(layer.draw(Offscreen.on(g), 0, 0, 10, 10, new Object[] {samples}, still));
        assertTrue(layer.draw(Offscreen.on(g), 0, 0, 10, 10, new Object[] {samples}, still));
        assertEquals(1, draws[0]);
        samples[1] = 3;
        assertTrue(layer.draw(Offscreen.on(g), 0, 0, 10, 10, new Object[] {samples}, still));
        assertEquals(2, draws[0]);
        g.translate(0.5f, 0);
        assertTrue(layer.draw(Offscreen.on(g), 0, 0, 10, 10, new Object[] {samples}, still));
        assertEquals(3, draws[0], "moved on the window");
        g.endDraw();
        assertFalse(layer.draw(Offscreen.on(new processing.core.PGraphics()), 0, 0, 10, 10, new Object[] {samples}, still));
    }

    /** At a screen density of 2 a copy at the layer's resolution would blur: nothing is layered, the frame is drawn whole. */
    @Test
    void atADensityOfTwoNothingIsLayered() {
        PGraphicsJava2D g = canvas(40, 40);
        g.beginDraw();
        g.pixelDensity = 2;
        int[] draws = new int[1];
        assertFalse(new StillLayer().draw(Offscreen.on(g), 0, 0, 10, 10, new Object[0], layer -> draws[0]++));
        assertEquals(0, draws[0]);
        g.pixelDensity = 1;
        g.endDraw();
    }
}
