package lagrange.web;

import java.util.ArrayDeque;
import java.util.Deque;
import lagrange.draw.Canvas;
import lagrange.draw.Face;
import lagrange.draw.Picture;
import org.teavm.jso.canvas.CanvasRenderingContext2D;
import org.teavm.jso.dom.html.HTMLCanvasElement;

/**
 * The project's canvas on an HTML canvas's 2D context, in its logical (CSS) pixels, drawn at
 * the screen's device pixels so that it is sharp at any {@code devicePixelRatio}. The transform
 * is kept here, not in the context's save / restore, because Processing's pushMatrix / popMatrix
 * leave the clip alone and the context's restore would end it: the context saves once, only to
 * clip. Strokes, caps and joins are Processing's; text is laid out by {@link BrowserText}.
 */
public final class BrowserCanvas implements Canvas {

    private static final double FULL_TURN = 2 * Math.PI;

    final ContextState state;
    final BrowserText text;
    private final int width;
    private final int height;
    private final double ratio;
    /** Where this canvas's device pixel (0, 0) lies on the surface: a layer's corner, else (0, 0). */
    private final int originX;
    private final int originY;
    /** The current transform: unit (x, y) is at (dx + scale x, dy + scale y) logical pixels. */
    private float scale = 1;
    private float dx;
    private float dy;
    private final Deque<float[]> saved = new ArrayDeque<>();
    private int fill = 0xFFFFFFFF;
    private boolean filled = true;
    private int stroke = 0xFF000000;
    private boolean stroked = true;
    private float weight = 1;
    private String cap = "round";
    private String join = "miter";
    /** The clip in device pixels (left, top, width, height), or null. */
    private double[] clip;
    private boolean shapeStarted;
    private final Pictures pictures;
    /** The page's pictures, decoded once for every canvas it makes (a resize makes a new one). */
    private static final Pictures DECODED = new Pictures();

    /**
     * @param element the HTML canvas, whose width and height are already its device pixels
     * @param width its width in logical pixels
     * @param ratio device pixels per logical pixel
     */
    public BrowserCanvas(HTMLCanvasElement element, int width, int height, double ratio) {
        this((CanvasRenderingContext2D) element.getContext("2d"), width, height, ratio, 0, 0, DECODED);
    }

    BrowserCanvas(CanvasRenderingContext2D context, int width, int height, double ratio, int originX, int originY,
            Pictures pictures) {
        this.state = new ContextState(context);
        this.text = new BrowserText(state);
        this.width = width;
        this.height = height;
        this.ratio = ratio;
        this.originX = originX;
        this.originY = originY;
        this.pictures = pictures;
    }

    /** A frame starts at the identity transform, with no clip; styles stay, as in Processing. */
    public void beginFrame() {
        noClip();
        saved.clear();
        scale = 1;
        dx = 0;
        dy = 0;
    }

    @Override
    public int width() {
        return width;
    }

    @Override
    public int height() {
        return height;
    }

    /** Whole device pixels per logical pixel, rounded up: a view asks only whether it is 1. */
    @Override
    public int density() {
        return (int) Math.ceil(ratio);
    }

    double ratio() {
        return ratio;
    }

    @Override
    public void background(int colour) {
        double[] kept = clip;
        noClip();
        CanvasRenderingContext2D context = state.context();
        state.transform(1, 0, 0);
        HTMLCanvasElement element = context.getCanvas();
        context.clearRect(0, 0, element.getWidth(), element.getHeight());
        state.fillStyle(CssColour.of(colour));
        context.fillRect(0, 0, element.getWidth(), element.getHeight());
        if (kept != null) {
            clipDevice(kept);
        }
    }

    @Override
    public void fill(int colour) {
        fill = colour;
        filled = true;
    }

    @Override
    public void noFill() {
        filled = false;
    }

    @Override
    public void stroke(int colour) {
        stroke = colour;
        stroked = true;
    }

    @Override
    public void noStroke() {
        stroked = false;
    }

    @Override
    public void strokeWeight(float weight) {
        this.weight = weight;
    }

    @Override
    public void strokeCap(int cap) {
        this.cap = cap == SQUARE ? "butt" : cap == PROJECT ? "square" : "round";
    }

    @Override
    public void strokeJoin(int join) {
        this.join = join == BEVEL ? "bevel" : join == ROUND ? "round" : "miter";
    }

    @Override
    public void line(float x1, float y1, float x2, float y2) {
        if (!stroked) {
            return;
        }
        CanvasRenderingContext2D context = place();
        context.beginPath();
        context.moveTo(x1, y1);
        context.lineTo(x2, y2);
        strokePath();
    }

    @Override
    public void rect(float x, float y, float width, float height) {
        CanvasRenderingContext2D context = place();
        context.beginPath();
        context.rect(x, y, width, height);
        paintPath();
    }

    @Override
    public void ellipse(float x, float y, float width, float height) {
        CanvasRenderingContext2D context = place();
        context.beginPath();
        context.ellipse(x, y, Math.abs(width) / 2, Math.abs(height) / 2, 0, 0, FULL_TURN);
        paintPath();
    }

    @Override
    public void beginShape() {
        place().beginPath();
        shapeStarted = false;
    }

    @Override
    public void vertex(float x, float y) {
        CanvasRenderingContext2D context = state.context();
        if (shapeStarted) {
            context.lineTo(x, y);
        } else {
            context.moveTo(x, y);
            shapeStarted = true;
        }
    }

    @Override
    public void endShape(int mode) {
        if (mode == CLOSE) {
            state.context().closePath();
        }
        paintPath();
    }

    @Override
    public void textFont(Face face) {
        text.face(face);
    }

    @Override
    public void textAlign(int horizontal, int vertical) {
        text.align(horizontal, vertical);
    }

    @Override
    public void text(String line, float x, float y) {
        place();
        text.draw(line, x, y, CssColour.of(fill));
    }

    @Override
    public float textWidth(String line) {
        return text.width(line);
    }

    @Override
    public float textAscent() {
        return text.ascent();
    }

    @Override
    public float textDescent() {
        return text.descent();
    }

    @Override
    public void clip(float x, float y, float width, float height) {
        double left = deviceX(Math.min(x, x + width));
        double top = deviceY(Math.min(y, y + height));
        double size = ratio * scale;
        clipDevice(new double[] {left, top, size * Math.abs(width), size * Math.abs(height)});
    }

    private void clipDevice(double[] rectangle) {
        noClip();
        CanvasRenderingContext2D context = state.context();
        context.save();
        state.transform(1, 0, 0);
        context.beginPath();
        context.rect(rectangle[0], rectangle[1], rectangle[2], rectangle[3]);
        context.clip();
        clip = rectangle;
    }

    @Override
    public void noClip() {
        if (clip != null) {
            state.context().restore();
            state.forget();
            clip = null;
        }
    }

    @Override
    public void pushMatrix() {
        saved.push(new float[] {scale, dx, dy});
    }

    @Override
    public void popMatrix() {
        float[] top = saved.pop();
        scale = top[0];
        dx = top[1];
        dy = top[2];
    }

    @Override
    public void translate(float x, float y) {
        dx += scale * x;
        dy += scale * y;
    }

    @Override
    public void scale(float factor) {
        scale *= factor;
    }

    @Override
    public void image(Picture picture, float sx, float sy, float sw, float sh, float x, float y, float width, float height) {
        CanvasRenderingContext2D context = place();
        pictures.draw(context, picture, sx, sy, sw, sh, x, y, width, height);
    }

    /** Whether every picture drawn so far was drawn: false while the browser still decodes one. */
    public boolean picturesShown() {
        return pictures.allDecoded();
    }

    @Override
    public Layer newLayer() {
        return new BrowserLayer(pictures);
    }

    /** Where canvas unit x lies in this canvas's device pixels. */
    double deviceX(float x) {
        return ratio * (dx + scale * x) - originX;
    }

    double deviceY(float y) {
        return ratio * (dy + scale * y) - originY;
    }

    /** Device pixels per canvas unit now. */
    double deviceScale() {
        return ratio * scale;
    }

    /** The transform as it is now, to draw a layer in the same units: scale, dx, dy. */
    float[] transform() {
        return new float[] {scale, dx, dy};
    }

    void setTransform(float[] transform) {
        scale = transform[0];
        dx = transform[1];
        dy = transform[2];
    }

    /** The context, with the current transform set on it. */
    private CanvasRenderingContext2D place() {
        state.transform(ratio * scale, ratio * dx - originX, ratio * dy - originY);
        return state.context();
    }

    private void paintPath() {
        if (filled && CssColour.alpha(fill) > 0) {
            state.fillStyle(CssColour.of(fill));
            state.context().fill();
        }
        strokePath();
    }

    private void strokePath() {
        if (stroked && weight > 0 && CssColour.alpha(stroke) > 0) {
            state.strokeStyle(CssColour.of(stroke));
            state.lineWidth(weight);
            state.lineCap(cap);
            state.lineJoin(join);
            state.context().stroke();
        }
    }
}
