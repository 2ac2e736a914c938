package lagrange.sketch;

import java.util.Arrays;
import java.util.Map;
import lagrange.curve.Curves;
import lagrange.curve.Scheme;
import processing.awt.PGraphicsJava2D;
import processing.core.PGraphics;

/**
 * The curves as they were when the held point was pressed, faded, drawn once per press into an
 * offscreen image and copied onto the window each frame: stroking thick antialiased curves is
 * what a frame of the curve mode costs, and while a point is dragged the subdivision curves move
 * only near it, so that each frame strokes only what moved.
 */
final class PressLayer {

    /** Per scheme, the press the layer shows, or -1 where it shows none. */
    private final int[] shownPresses = new int[Scheme.values().length];
    private final int[] wantedPresses = new int[Scheme.values().length];
    private PGraphicsJava2D layer;

    /**
     * Draws, back to front in {@code order}, the press-time curve of each scheme whose moved
     * parts are being compared; the layer is drawn again only after another press, another set
     * of compared schemes or another window size.
     */
    void draw(PGraphics g, Curves curves, Scheme[] order, Map<Scheme, CurveStroke> strokes) {
        boolean any = false;
        for (Scheme scheme : order) {
            boolean comparing = curves.comparing(scheme);
            wantedPresses[scheme.ordinal()] = comparing ? curves.pressVersion(scheme) : -1;
            any |= comparing;
        }
        if (!any) {
            return;
        }
        if (layer == null || layer.width != g.width || layer.height != g.height
                || !Arrays.equals(shownPresses, wantedPresses)) {
            redraw(g, curves, order, strokes);
        }
        g.image(layer, 0, 0);
    }

    private void redraw(PGraphics g, Curves curves, Scheme[] order, Map<Scheme, CurveStroke> strokes) {
        if (layer == null || layer.width != g.width || layer.height != g.height) {
            layer = new PGraphicsJava2D();
            layer.setParent(g.parent);
            layer.setPrimary(false);
            layer.smooth(g.smooth);
            layer.setSize(g.width, g.height);
        }
        layer.beginDraw();
        layer.clear();
        for (Scheme scheme : order) {
            if (wantedPresses[scheme.ordinal()] >= 0) {
                strokes.get(scheme).drawAtPress(layer, curves);
            }
        }
        layer.endDraw();
        System.arraycopy(wantedPresses, 0, shownPresses, 0, shownPresses.length);
    }
}
