package lagrange.sketch;

import java.awt.Graphics2D;
import java.awt.image.BufferedImage;
import java.util.function.Consumer;
import lagrange.draw.Canvas;
import processing.awt.PGraphicsJava2D;
import processing.core.PMatrix2D;

/**
 * A {@link Canvas.Layer} of Processing's Java2D renderer: an offscreen Java2D graphics of the
 * rectangle's whole pixels, kept as an opaque image so that the copy each frame is a blit, not a
 * blend per pixel. It copies only where that gives the very pixels drawing would: a window of
 * density 1 and a transform that only scales uniformly and moves.
 */
final class Java2DLayer implements Canvas.Layer {

    /** The frame's ground, which the copy replaces: the layer is opaque. */
    private static final int WHITE = 255;

    private final PGraphicsJava2D window;
    private PGraphicsJava2D layer;
    private BufferedImage opaque;
    private Placement shown;

    Java2DLayer(PGraphicsJava2D window) {
        this.window = window;
    }

    /**
     * The window's transform (scale, then offset, in window pixels) and the whole pixels the
     * rectangle covers on it, from its corner (left, top), one pixel more each way.
     */
    private record Placement(float scale, float dx, float dy, int left, int top, int width, int height) {

        static Placement of(PGraphicsJava2D g, float x, float y, float width, float height) {
            if (g.g2 == null || g.pixelDensity != 1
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

    @Override
    public boolean copy(Canvas canvas, float x, float y, float width, float height, boolean stale, Consumer<Canvas> still) {
        Placement placement = Placement.of(window, x, y, width, height);
        if (placement == null) {
            return false;
        }
        if (stale || opaque == null || !placement.equals(shown)) {
            redraw(placement, still);
            shown = placement;
        }
        window.pushMatrix();
        window.resetMatrix();
        window.g2.drawImage(opaque, placement.left(), placement.top(), null);
        window.popMatrix();
        return true;
    }

    private void redraw(Placement placement, Consumer<Canvas> still) {
        if (layer == null || layer.width != placement.width() || layer.height != placement.height()) {
            layer = new PGraphicsJava2D();
            layer.setParent(window.parent);
            layer.setPrimary(false);
            layer.setSize(placement.width(), placement.height());
        }
        layer.smooth(window.smooth);
        layer.beginDraw();
        layer.background(WHITE);
        // the window's own transform less the layer's corner, a whole pixel: every edge lands on
        // the same fraction of a pixel as on the window, and is antialiased alike
        layer.applyMatrix(placement.scale(), 0, placement.dx() - placement.left(),
                0, placement.scale(), placement.dy() - placement.top());
        still.accept(new ProcessingCanvas(layer));
        layer.endDraw();
        if (!(layer.image instanceof BufferedImage image)) {
            throw new IllegalStateException("a Java2D layer without an image");
        }
        if (opaque == null || opaque.getWidth() != image.getWidth() || opaque.getHeight() != image.getHeight()) {
            opaque = new BufferedImage(image.getWidth(), image.getHeight(), BufferedImage.TYPE_INT_RGB);
        }
        Graphics2D copy = opaque.createGraphics();
        copy.drawImage(image, 0, 0, null);
        copy.dispose();
    }
}
