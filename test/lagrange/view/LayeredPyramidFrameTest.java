package lagrange.view;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.function.Consumer;
import lagrange.draw.Canvas;
import lagrange.draw.Face;
import lagrange.mode.Mode.Arrow;
import lagrange.plot.FunctionPlot;
import lagrange.view.plot.FunctionPlotView;
import lagrange.view.plot.PyramidPanel;
import lagrange.window.Layout;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import processing.awt.PGraphicsJava2D;

/**
 * The pyramid's frames with their still layers (the stage's still runs and header; the panel's
 * cells and the texts a drag leaves alone) are pixel for pixel the same frames drawn whole, on
 * a canvas that offers no layer: what a layer keeps is only ever a faster way of drawing the
 * same picture. Checked through a drag, and after each change that moves the panel's texts
 * while the point is held, at 1920 x 1080 (the column beside the stage) and 600 x 600 (the band
 * below it). At 600 x 600 only the band is compared: there the stage's own layer leaves the
 * moving curves out from under the header's 92%-opaque bands, which the whole drawing tints
 * them through (a known difference of that layer, older than the panel's).
 */
class LayeredPyramidFrameTest {

    /** The plot FrameBenchmark times: 10 constraints, the pyramid at t* = 300, level 2, point 4 held. */
    private static FunctionPlot held() {
        FunctionPlot plot = new FunctionPlot(Layout.STAGE, Layout.STAGE);
        for (int t = 50; plot.count() < FunctionPlot.MAX_CONSTRAINTS; t += 100) {
            plot.key('.', t, 250);
        }
        plot.key('v', 0, 0);
        plot.hover(300, 300);
        plot.arrow(Arrow.UP);
        plot.press(plot.t(4), plot.y(4));
        return plot;
    }

    private static PGraphicsJava2D canvas(int width, int height) {
        PGraphicsJava2D g = new PGraphicsJava2D();
        g.setParent(Offscreen.APPLET);
        g.setPrimary(false);
        g.smooth(4);
        g.setSize(width, height);
        return g;
    }

    /**
     * A frame on {@code canvas} (of g), laid out as the window lays it out; its pixels, those of
     * the stage left out (set to 0) in a square window.
     */
    private static int[] draw(Frame frame, PGraphicsJava2D g, Canvas canvas, View view) {
        Frame.Content content = new Frame.Content(view, 0, 3, "", java.util.List.of());
        g.beginDraw();
        Layout layout = frame.layout(canvas, content);
        frame.draw(canvas, layout, content);
        g.endDraw();
        g.loadPixels();
        int[] pixels = g.pixels.clone();
        if (!layout.wide()) {
            int stageBottom = (int) Math.ceil(layout.stageY() + Layout.STAGE * layout.scale()) + 1;
            java.util.Arrays.fill(pixels, 0, Math.min(pixels.length, stageBottom * g.width), 0);
        }
        return pixels;
    }

    /** The same frame, drawn whole: a canvas with no layer of its own. */
    private static int[] whole(FunctionPlot plot, int width, int height) {
        PGraphicsJava2D g = canvas(width, height);
        return draw(new Frame(Offscreen.HEADER, Offscreen.FONTS), g, new WholeCanvas(Offscreen.on(g)), new FunctionPlotView(plot, Offscreen.FONTS));
    }

    @ParameterizedTest
    @ValueSource(strings = {"drag", "drag sideways", "another point", "probe", "level", "hold t*", "release",
        "two points between frames", "a point sideways between frames", "probe and a drag between frames"})
    void aLayeredFrameIsTheFrameDrawnWhole(String change) {
        for (int[] size : new int[][] {{1920, 1080}, {600, 600}}) {
            FunctionPlot plot = held();
            FunctionPlotView view = new FunctionPlotView(plot, Offscreen.FONTS);
            Frame frame = new Frame(Offscreen.HEADER, Offscreen.FONTS);
            PGraphicsJava2D g = canvas(size[0], size[1]);
            String where = change + " at " + size[0] + " x " + size[1];
            for (int step = 1; step <= 3; step++) { // a drag: each frame's layers drawn or copied
                plot.drag(plot.t(4), plot.y(4) + step);
                assertArrayEquals(whole(plot, size[0], size[1]), draw(frame, g, Offscreen.on(g), view),
                        where + ", dragged " + step);
            }
            changes(change).accept(plot);
            assertArrayEquals(whole(plot, size[0], size[1]), draw(frame, g, Offscreen.on(g), view), where);
            int selected = Math.max(0, plot.selected());
            plot.drag(plot.t(selected), plot.y(selected) - 5);
            assertArrayEquals(whole(plot, size[0], size[1]), draw(frame, g, Offscreen.on(g), view),
                    where + ", then dragged");
        }
    }

    /**
     * With one point its weight is 1 wherever t* is, and its value and t stay: a probe move
     * changes no number the panel keeps but t* in its title, which the next frame shows.
     */
    @Test
    void withOnePointTheTitleFollowsTheProbe() {
        FunctionPlot plot = new FunctionPlot(Layout.STAGE, Layout.STAGE);
        while (plot.n() > 1) {
            plot.key(',', 0, 0);
        }
        plot.key('v', 0, 0);
        plot.hover(300, 300);
        FunctionPlotView view = new FunctionPlotView(plot, Offscreen.FONTS);
        Frame frame = new Frame(Offscreen.HEADER, Offscreen.FONTS);
        PGraphicsJava2D g = canvas(1920, 1080);
        for (int frames = 0; frames < 3; frames++) { // the first computes all afresh; the next keep the title in the layer
            draw(frame, g, Offscreen.on(g), view);
            plot.arrow(Arrow.RIGHT);
        }
        assertArrayEquals(whole(plot, 1920, 1080), draw(frame, g, Offscreen.on(g), view));
    }

    /**
     * The layer is in use, not drawn again each frame: while point 4 of 10 is dragged up and
     * down at 1920 x 1080, the panel writes over it only the 30 values that blend the point, of
     * the 187 texts it writes whole (55 names, 55 values, 55 blend weights and t's, the title's
     * 2 lines and the 20 weights' lines).
     */
    @Test
    void whileAPointIsDraggedUpOrDownThePanelWritesOnlyTheValuesThatBlendIt() {
        FunctionPlot plot = held();
        FunctionPlotView view = new FunctionPlotView(plot, Offscreen.FONTS);
        Frame frame = new Frame(Offscreen.HEADER, Offscreen.FONTS);
        PGraphicsJava2D g = canvas(1920, 1080);
        Counting window = new Counting(Offscreen.on(g), true);
        double pressedY = plot.y(4);
        for (int step = 1; step <= 4; step++) { // one and two units below the press in turn, as FrameBenchmark drags
            plot.drag(plot.t(4), pressedY + 1 + step % 2);
            window.panelTexts = 0;
            draw(frame, g, window, view);
        }
        assertEquals(30, window.panelTexts);
        PGraphicsJava2D other = canvas(1920, 1080);
        Counting whole = new Counting(Offscreen.on(other), false);
        draw(new Frame(Offscreen.HEADER, Offscreen.FONTS), other, whole, new FunctionPlotView(plot, Offscreen.FONTS));
        assertEquals(187, whole.panelTexts);
    }

    private static Consumer<FunctionPlot> changes(String change) {
        return switch (change) {
            case "drag" -> plot -> plot.drag(plot.t(4), plot.y(4) - 40);
            case "drag sideways" -> plot -> plot.drag(plot.t(4) + 7, plot.y(4));
            case "another point" -> plot -> {
                plot.release();
                plot.press(plot.t(7), plot.y(7));
                plot.drag(plot.t(7), plot.y(7) + 9);
            };
            case "probe" -> plot -> plot.arrow(Arrow.RIGHT);
            case "level" -> plot -> plot.arrow(Arrow.UP);
            case "hold t*" -> plot -> plot.key('t', 0, 0);
            case "release" -> FunctionPlot::release;
            // the last computation keeps what the frame before drew otherwise: only the texts tell
            case "two points between frames" -> plot -> {
                plot.release();
                plot.press(plot.t(7), plot.y(7));
                plot.drag(plot.t(7) + 3, plot.y(7) + 9);
                plot.pyramid().atProbe();
                plot.release();
                plot.press(plot.t(4), plot.y(4));
                plot.drag(plot.t(4), plot.y(4) + 1);
            };
            // points 5 to 9 are all at y = 250: moving 9 sideways changes the s of the runs that
            // end at it, not their values; those that also blend point 4 are drawn each frame
            case "a point sideways between frames" -> plot -> {
                plot.release();
                plot.press(plot.t(9), plot.y(9));
                plot.drag(plot.t(9) + 5, plot.y(9));
                plot.pyramid().atProbe();
                plot.release();
                plot.press(plot.t(4), plot.y(4));
                plot.drag(plot.t(4), plot.y(4) + 1);
            };
            case "probe and a drag between frames" -> plot -> {
                plot.arrow(Arrow.RIGHT);
                plot.pyramid().atProbe();
                plot.drag(plot.t(4), plot.y(4) + 1);
            };
            default -> throw new IllegalArgumentException(change);
        };
    }

    /** The window's canvas, counting the texts written in the panel's face; with its layers or none. */
    private static final class Counting extends WholeCanvas {

        private final boolean layered;
        private Face face;
        int panelTexts;

        Counting(Canvas drawn, boolean layered) {
            super(drawn);
            this.layered = layered;
        }

        @Override
        public Layer newLayer() {
            return layered ? drawn.newLayer() : Layer.NONE;
        }

        @Override
        public void textFont(Face face) {
            this.face = face;
            super.textFont(face);
        }

        @Override
        public void text(String text, float x, float y) {
            panelTexts += PyramidPanel.SMALL.equals(face) ? 1 : 0;
            super.text(text, x, y);
        }
    }
}
