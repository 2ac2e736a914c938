package lagrange.sketch;

import java.awt.Font;
import java.awt.RenderingHints;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.util.Map;
import java.util.WeakHashMap;
import java.util.concurrent.ConcurrentHashMap;
import javax.imageio.ImageIO;
import lagrange.draw.Canvas;
import lagrange.draw.Face;
import lagrange.draw.Picture;
import processing.awt.PGraphicsJava2D;
import processing.core.PFont;
import processing.core.PGraphics;
import processing.core.PImage;

/**
 * The project's canvas on Processing's graphics: the one adapter between the views and
 * Processing. Every call is Processing's own of the same name; what Processing lacks, it adds
 * here: faces by name (made once, shared), pictures from their bytes (decoded once), Java2D
 * layers, and aliased hairlines.
 */
public final class ProcessingCanvas implements Canvas {

    /** Processing's font of each face, made from the AWT font of its family, smooth at any size. */
    private static final Map<Face, PFont> FONTS = new ConcurrentHashMap<>();
    /** Each picture decoded once; null where its bytes are no image Java reads. */
    private static final Map<Picture, PImage> IMAGES = new WeakHashMap<>();

    private final PGraphics g;

    public ProcessingCanvas(PGraphics g) {
        this.g = g;
    }

    /** Whether this canvas draws on {@code graphics}. */
    boolean draws(PGraphics graphics) {
        return g == graphics;
    }

    /** Processing's font for a face. */
    public static PFont font(Face face) {
        return FONTS.computeIfAbsent(face, f -> new PFont(
                new Font(f.family(), f.bold() ? Font.BOLD : Font.PLAIN, 1).deriveFont(f.size()), true));
    }

    @Override
    public int width() {
        return g.width;
    }

    @Override
    public int height() {
        return g.height;
    }

    @Override
    public int density() {
        return g.pixelDensity;
    }

    @Override
    public void background(int colour) {
        g.background(colour);
    }

    @Override
    public void fill(int colour) {
        g.fill(colour);
    }

    @Override
    public void fill(int colour, int alpha) {
        g.fill(colour, alpha);
    }

    @Override
    public void fill(float red, float green, float blue, float alpha) {
        g.fill(red, green, blue, alpha);
    }

    @Override
    public void noFill() {
        g.noFill();
    }

    @Override
    public void stroke(int colour) {
        g.stroke(colour);
    }

    @Override
    public void noStroke() {
        g.noStroke();
    }

    @Override
    public void antialiasing(boolean on) {
        if (g instanceof PGraphicsJava2D java2d && java2d.g2 != null && g.smooth > 0) {
            java2d.g2.setRenderingHint(RenderingHints.KEY_ANTIALIASING,
                    on ? RenderingHints.VALUE_ANTIALIAS_ON : RenderingHints.VALUE_ANTIALIAS_OFF);
        }
    }

    @Override
    public void strokeWeight(float weight) {
        g.strokeWeight(weight);
    }

    @Override
    public void strokeCap(int cap) {
        g.strokeCap(cap);
    }

    @Override
    public void strokeJoin(int join) {
        g.strokeJoin(join);
    }

    @Override
    public void line(float x1, float y1, float x2, float y2) {
        g.line(x1, y1, x2, y2);
    }

    @Override
    public void rect(float x, float y, float width, float height) {
        g.rect(x, y, width, height);
    }

    @Override
    public void rect(float x, float y, float width, float height, float radius) {
        g.rect(x, y, width, height, radius);
    }

    @Override
    public void ellipse(float x, float y, float width, float height) {
        g.ellipse(x, y, width, height);
    }

    @Override
    public void beginShape() {
        g.beginShape();
    }

    @Override
    public void vertex(float x, float y) {
        g.vertex(x, y);
    }

    @Override
    public void endShape(int mode) {
        g.endShape(mode);
    }

    @Override
    public void textFont(Face face) {
        g.textFont(font(face));
    }

    @Override
    public void textAlign(int horizontal, int vertical) {
        g.textAlign(horizontal, vertical);
    }

    @Override
    public void text(String text, float x, float y) {
        g.text(text, x, y);
    }

    @Override
    public float textWidth(String text) {
        return g.textWidth(text);
    }

    @Override
    public float textAscent() {
        return g.textAscent();
    }

    @Override
    public float textDescent() {
        return g.textDescent();
    }

    @Override
    public void clip(float x, float y, float width, float height) {
        g.clip(x, y, width, height);
    }

    @Override
    public void noClip() {
        g.noClip();
    }

    @Override
    public void pushMatrix() {
        g.pushMatrix();
    }

    @Override
    public void popMatrix() {
        g.popMatrix();
    }

    @Override
    public void translate(float x, float y) {
        g.translate(x, y);
    }

    @Override
    public void scale(float factor) {
        g.scale(factor);
    }

    @Override
    public void image(Picture picture, float sx, float sy, float sw, float sh, float x, float y, float width, float height) {
        PImage image = image(picture);
        if (image != null) {
            g.image(image, x, y, width, height, Math.round(sx), Math.round(sy), Math.round(sx + sw), Math.round(sy + sh));
        }
    }

    private static PImage image(Picture picture) {
        synchronized (IMAGES) {
            return IMAGES.computeIfAbsent(picture, p -> {
                try {
                    java.awt.image.BufferedImage decoded = ImageIO.read(new ByteArrayInputStream(p.encoded()));
                    return decoded == null ? null : new PImage(decoded);
                } catch (IOException | RuntimeException unreadable) {
                    return null;
                }
            });
        }
    }

    @Override
    public Layer newLayer() {
        return g instanceof PGraphicsJava2D java2d ? new Java2DLayer(java2d) : Layer.NONE;
    }
}
