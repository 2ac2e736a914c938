package lagrange.view;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.List;
import lagrange.draw.Canvas;
import lagrange.draw.Face;
import processing.awt.PGraphicsJava2D;

/**
 * A canvas that draws a frame on an offscreen Java2D canvas of the window's size and records,
 * in window pixels, where each text, disk and polyline went: what a student sees, for tests that
 * ask whether a text is whole inside the window, clear of a dot or of a curve, large enough.
 * It offers no layer, so that what a layer would keep is drawn, and so recorded, every frame.
 */
public final class DrawnScene extends DelegatingCanvas {

    /** A text line as drawn: its box in window pixels (left, top, right, bottom), its size in window pixels, the clip it was drawn in. */
    public record Text(String text, float left, float top, float right, float bottom, float pixels, float[] clip) {

        /** Whether the two boxes share more than a pixel's sliver. */
        public boolean overlaps(float l, float t, float r, float b) {
            return Math.min(right, r) - Math.max(left, l) > 1 && Math.min(bottom, b) - Math.max(top, t) > 1;
        }
    }

    /** A disk's box in window pixels. */
    public record Disk(float left, float top, float right, float bottom) {
    }

    public final List<Text> texts = new ArrayList<>();
    public final List<Disk> disks = new ArrayList<>();
    /** Each shape's vertices in window pixels, x then y. */
    public final List<float[]> polylines = new ArrayList<>();
    private final PGraphicsJava2D g;
    private boolean read;
    private final Deque<float[]> saved = new ArrayDeque<>();
    private float scale = 1;
    private float dx;
    private float dy;
    private Face face;
    private int alignX = LEFT;
    private int alignY = BASELINE;
    private float[] clip;
    private final List<Float> shape = new ArrayList<>();

    public DrawnScene(int width, int height) {
        this(offscreen(width, height));
    }

    private DrawnScene(PGraphicsJava2D g) {
        super(Offscreen.on(g));
        this.g = g;
        clip = new float[] {0, 0, g.width, g.height};
    }

    /** An offscreen Java2D canvas of this size, begun, as the window's is each frame. */
    private static PGraphicsJava2D offscreen(int width, int height) {
        PGraphicsJava2D g = new PGraphicsJava2D();
        g.setParent(Offscreen.APPLET);
        g.setPrimary(false);
        g.smooth(4);
        g.setSize(width, height);
        g.beginDraw();
        return g;
    }

    /** The colour drawn at window pixel (x, y), ARGB: read once the frame is drawn, so draw nothing after. */
    public int pixel(int x, int y) {
        if (!read) {
            g.loadPixels();
            read = true;
        }
        return g.pixels[y * g.width + x];
    }

    /** The frame of {@code content} drawn on a new scene of this size, laid out as the window lays it out. */
    public static DrawnScene of(Frame.Content content, int width, int height) {
        DrawnScene scene = new DrawnScene(width, height);
        Frame frame = new Frame(Offscreen.HEADER, Offscreen.FONTS);
        frame.draw(scene, frame.layout(scene, content), content);
        return scene;
    }

    /** The texts that contain {@code part}. */
    public List<Text> textsWith(String part) {
        return texts.stream().filter(t -> t.text().contains(part)).toList();
    }

    private float x(float x) {
        return x * scale + dx;
    }

    private float y(float y) {
        return y * scale + dy;
    }

    @Override
    public void text(String text, float x, float y) {
        drawn.text(text, x, y);
        float width = drawn.textWidth(text);
        float ascent = drawn.textAscent();
        float descent = drawn.textDescent();
        float left = alignX == CENTER ? x - width / 2 : alignX == RIGHT ? x - width : x;
        float top = alignY == TOP ? y : alignY == CENTER ? y - (ascent + descent) / 2
                : alignY == BOTTOM ? y - ascent - descent : y - ascent;
        texts.add(new Text(text, x(left), y(top), x(left + width), y(top + ascent + descent),
                face == null ? 0 : face.size() * scale, clip.clone()));
    }

    @Override
    public void ellipse(float x, float y, float width, float height) {
        drawn.ellipse(x, y, width, height);
        disks.add(new Disk(x(x - width / 2), y(y - height / 2), x(x + width / 2), y(y + height / 2)));
    }

    @Override
    public void beginShape() {
        drawn.beginShape();
        shape.clear();
    }

    @Override
    public void vertex(float x, float y) {
        drawn.vertex(x, y);
        shape.add(x(x));
        shape.add(y(y));
    }

    @Override
    public void endShape(int mode) {
        drawn.endShape(mode);
        float[] vertices = new float[shape.size()];
        for (int i = 0; i < vertices.length; i++) {
            vertices[i] = shape.get(i);
        }
        polylines.add(vertices);
    }

    @Override
    public void line(float x1, float y1, float x2, float y2) {
        drawn.line(x1, y1, x2, y2);
        polylines.add(new float[] {x(x1), y(y1), x(x2), y(y2)});
    }

    @Override
    public void textFont(Face face) {
        this.face = face;
        drawn.textFont(face);
    }

    @Override
    public void textAlign(int horizontal, int vertical) {
        alignX = horizontal;
        alignY = vertical;
        drawn.textAlign(horizontal, vertical);
    }

    @Override
    public void clip(float x, float y, float width, float height) {
        clip = new float[] {x(x), y(y), x(x + width), y(y + height)};
        drawn.clip(x, y, width, height);
    }

    @Override
    public void noClip() {
        clip = new float[] {0, 0, width(), height()};
        drawn.noClip();
    }

    @Override
    public void pushMatrix() {
        saved.push(new float[] {scale, dx, dy});
        drawn.pushMatrix();
    }

    @Override
    public void popMatrix() {
        float[] back = saved.pop();
        scale = back[0];
        dx = back[1];
        dy = back[2];
        drawn.popMatrix();
    }

    @Override
    public void translate(float x, float y) {
        dx += x * scale;
        dy += y * scale;
        drawn.translate(x, y);
    }

    @Override
    public void scale(float factor) {
        scale *= factor;
        drawn.scale(factor);
    }
}
