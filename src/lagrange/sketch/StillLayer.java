package lagrange.sketch;

import java.awt.image.BufferedImage;
import java.util.Arrays;
import java.util.function.Consumer;
import processing.awt.PGraphicsJava2D;
import processing.core.PGraphics;
import processing.core.PMatrix2D;

/**
 * What stays still in a rectangle of the frame while the rest moves (the header and the
 * pyramid's grey runs away from a held point; the pyramid panel's tinted cells), drawn once into an
 * opaque image at the window's resolution and copied each frame as a blit, as the curve mode's
 * {@link PressLayer} does for its press-time curves. It is drawn again whenever its key, which
 * holds every input the still part is drawn from, differs from the one it was drawn for, or the
 * rectangle lies elsewhere on the window: so it never shows anything stale.
 */
public final class StillLayer {

    /** A view whose drawing parts into what a drag leaves alone and what it moves. */
    public interface Parts {

        /**
         * Everything {@link #drawStill} reads, as numbers, strings and arrays (the layer keeps
         * its own copy of each array), or null when nothing is still now: then the view is drawn
         * whole, by {@link View#draw}.
         */
        Object[] stillKey();

        /** What the key says, in stage units, on the frame's white ground. */
        void drawStill(PGraphics g);

        /** The rest, over it: the still and the moving part together are {@link View#draw}. */
        void drawMoving(PGraphics g);
    }

    private PGraphicsJava2D layer;
    /** The layer as an opaque image, so that the copy each frame is a blit, not a blend per pixel. */
    private BufferedImage opaque;
    private Object[] shownKey;
    private Placement shownPlacement;

    /**
     * Copies onto g the rectangle from (x, y), {@code width} by {@code height} in g's current
     * units, as {@code still} draws it (in those units and g's transform, on the frame's white
     * ground), drawing it again first when {@code key} (compared element by element, arrays by
     * content) or g's transform changed. Returns false, and draws nothing, where a copy could
     * not be the same pixels as drawing: not Java2D, a screen density other than 1, a rotated
     * or stretched transform.
     */
    public boolean draw(PGraphics g, float x, float y, float width, float height, Object[] key, Consumer<PGraphics> still) {
        Placement placement = Placement.of(g, x, y, width, height);
        if (placement == null) {
            return false;
        }
        if (opaque == null || !placement.equals(shownPlacement) || !Arrays.deepEquals(key, shownKey)) {
            redraw(g, placement, still);
            shownKey = copy(key);
            shownPlacement = placement;
        }
        g.pushMatrix();
        g.resetMatrix();
        ((PGraphicsJava2D) g).g2.drawImage(opaque, placement.left(), placement.top(), null);
        g.popMatrix();
        return true;
    }

    /**
     * g's transform (scale, then offset, in window pixels) and the whole pixels the rectangle
     * covers on the window, from its corner (left, top), one pixel more each way.
     */
    private record Placement(float scale, float dx, float dy, int left, int top, int width, int height) {

        static Placement of(PGraphics g, float x, float y, float width, float height) {
            if (!(g instanceof PGraphicsJava2D java2d) || java2d.g2 == null || g.pixelDensity != 1
                    || !(g.getMatrix() instanceof PMatrix2D m) || m.m01 != 0 || m.m10 != 0 || m.m00 != m.m11) {
                return null;
            }
            int left = (int) Math.floor(m.m00 * x + m.m02);
            int top = (int) Math.floor(m.m11 * y + m.m12);
            return new Placement(m.m00, m.m02, m.m12, left, top,
                    (int) Math.ceil(m.m00 * (x + width) + m.m02) - left + 1,
                    (int) Math.ceil(m.m11 * (y + height) + m.m12) - top + 1);
        }
    }

    private void redraw(PGraphics g, Placement placement, Consumer<PGraphics> still) {
        if (layer == null || layer.width != placement.width() || layer.height != placement.height()) {
            layer = new PGraphicsJava2D();
            layer.setParent(g.parent);
            layer.setPrimary(false);
            layer.setSize(placement.width(), placement.height());
        }
        layer.smooth(g.smooth);
        layer.beginDraw();
        layer.background(Sketch.BACKGROUND); // opaque: the copy replaces the frame's white ground
        // g's own transform less the layer's corner, a whole pixel: every edge lands on the
        // same fraction of a pixel as on the window, and is antialiased alike
        layer.applyMatrix(placement.scale(), 0, placement.dx() - placement.left(),
                0, placement.scale(), placement.dy() - placement.top());
        still.accept(layer);
        layer.endDraw();
        if (!(layer.image instanceof BufferedImage image)) {
            throw new IllegalStateException("a Java2D layer without an image");
        }
        if (opaque == null || opaque.getWidth() != image.getWidth() || opaque.getHeight() != image.getHeight()) {
            opaque = new BufferedImage(image.getWidth(), image.getHeight(), BufferedImage.TYPE_INT_RGB);
        }
        java.awt.Graphics2D copy = opaque.createGraphics();
        copy.drawImage(image, 0, 0, null);
        copy.dispose();
    }

    /** The key as it is now: arrays copied, since the models refill theirs in place. */
    private static Object[] copy(Object[] key) {
        Object[] copy = key.clone();
        for (int k = 0; k < copy.length; k++) {
            if (copy[k] instanceof double[] values) {
                copy[k] = values.clone();
            } else if (copy[k] instanceof int[] values) {
                copy[k] = values.clone();
            } else if (copy[k] instanceof Object[] nested) {
                copy[k] = copy(nested);
            }
        }
        return copy;
    }
}
