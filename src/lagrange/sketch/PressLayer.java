package lagrange.sketch;

import java.awt.image.BufferedImage;
import java.util.Arrays;
import java.util.Map;
import java.util.function.Consumer;
import lagrange.curve.Curves;
import lagrange.curve.Scheme;
import lagrange.window.Layout;
import processing.awt.PGraphicsJava2D;
import processing.core.PGraphics;

/**
 * The curves as they were when the held point was pressed, faded, and what stays still while it
 * is held (the control polygon's edges away from it), drawn once per press into an offscreen
 * image and copied onto the window each frame: stroking long antialiased lines is what a frame
 * of the curve mode costs, and while a point is dragged the subdivision curves move only near
 * it, so that each frame strokes only what moved. The layer is opaque, filled with
 * the frame's background, so that copying it is a blit: it is drawn first, under everything.
 */
public final class PressLayer {

    /** Per scheme, the press the layer shows, or -1 where it shows none. */
    private final int[] shownPresses = new int[Scheme.values().length];
    private final int[] wantedPresses = new int[Scheme.values().length];
    private PGraphicsJava2D layer;
    private Placement shownPlacement;
    /** The layer as an opaque image, so that the copy each frame is a blit, not a blend per pixel. */
    private BufferedImage opaque;

    /**
     * Draws, back to front in {@code order}, the press-time curve of each scheme whose moved
     * parts are being compared, and over them what {@code still} draws, which must not change
     * while the point is held; the layer is drawn again only after another press, another set
     * of compared schemes or another window size. Returns whether it drew the layer: false
     * while no point is held.
     */
    public boolean draw(PGraphics g, Curves curves, Scheme[] order, Map<Scheme, CurveStroke> strokes,
            Consumer<PGraphics> still) {
        boolean any = false;
        for (Scheme scheme : order) {
            boolean comparing = curves.comparing(scheme);
            wantedPresses[scheme.ordinal()] = comparing ? curves.pressVersion(scheme) : -1;
            any |= comparing;
        }
        if (!any) {
            return false;
        }
        Placement placement = Placement.of(g);
        if (layer == null || !placement.equals(shownPlacement) || !Arrays.equals(shownPresses, wantedPresses)) {
            redraw(g, placement, curves, order, strokes, still);
        }
        copy(g, placement);
        return true;
    }

    /**
     * Where the stage lies on g, as the frame's transform says (window pixels, before the
     * screen's density): the layer is the stage's square at that scale, its corner on the
     * whole pixel at or before the stage's, so that copying it is a blit.
     */
    private record Placement(float x, float y, float scale, int side) {

        static Placement of(PGraphics g) {
            processing.core.PMatrix2D m = (processing.core.PMatrix2D) g.getMatrix();
            float density = g.pixelDensity;
            float x = m.m02 / density;
            float y = m.m12 / density;
            float scale = m.m00 / density;
            return new Placement(x, y, scale, (int) Math.ceil(Layout.STAGE * scale) + 1);
        }
    }

    /**
     * The layer onto g at its whole-pixel corner, with none of the stage's scale (the frame's
     * clip to the stage stays). Processing's image() blends it from its cache pixel by pixel,
     * through Java2D's interpolating transform even at 1:1; onto a Java2D canvas the opaque copy
     * drawn at an integer offset is a blit, the same pixels.
     */
    private void copy(PGraphics g, Placement placement) {
        g.pushMatrix();
        g.resetMatrix();
        int x = (int) Math.floor(placement.x());
        int y = (int) Math.floor(placement.y());
        if (g instanceof PGraphicsJava2D java2d && java2d.g2 != null && opaque != null && g.pixelDensity == 1) {
            java2d.g2.drawImage(opaque, x, y, null);
        } else {
            g.image(layer, x, y);
        }
        g.popMatrix();
    }

    private void redraw(PGraphics g, Placement placement, Curves curves, Scheme[] order,
            Map<Scheme, CurveStroke> strokes, Consumer<PGraphics> still) {
        if (layer == null || layer.width != placement.side()) {
            layer = new PGraphicsJava2D();
            layer.setParent(g.parent);
            layer.setPrimary(false);
            layer.smooth(g.smooth);
            layer.setSize(placement.side(), placement.side());
        }
        layer.beginDraw();
        layer.background(Sketch.BACKGROUND); // opaque: the copy replaces the frame's background
        layer.translate(placement.x() - (float) Math.floor(placement.x()), placement.y() - (float) Math.floor(placement.y()));
        layer.scale(placement.scale());
        for (Scheme scheme : order) {
            if (wantedPresses[scheme.ordinal()] >= 0) {
                strokes.get(scheme).drawAtPress(layer, curves);
            }
        }
        still.accept(layer);
        layer.endDraw();
        opaque = null;
        if (layer.image instanceof BufferedImage image && layer.pixelDensity == 1) {
            opaque = new BufferedImage(image.getWidth(), image.getHeight(), BufferedImage.TYPE_INT_RGB);
            java.awt.Graphics2D copy = opaque.createGraphics();
            copy.drawImage(image, 0, 0, null);
            copy.dispose();
        }
        System.arraycopy(wantedPresses, 0, shownPresses, 0, shownPresses.length);
        shownPlacement = placement;
    }
}
