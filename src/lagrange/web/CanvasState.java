package lagrange.web;

import lagrange.draw.Canvas;
import lagrange.draw.Face;
import org.teavm.jso.canvas.CanvasRenderingContext2D;

/**
 * What a {@link BrowserCanvas} keeps between its calls, as Processing's PGraphics keeps it: the
 * surface's size and density, the styles ({@link PathStyle}), the text's face and alignment
 * ({@link BrowserText}), the transform ({@link UnitTransform}) and the clip ({@link DeviceClip}),
 * and where a canvas unit lies in device pixels. The drawing calls are the subclass's.
 */
abstract class CanvasState implements Canvas {

    final ContextState state;
    final BrowserText text;
    final PathStyle style = new PathStyle();
    final DeviceClip clip;
    private final UnitTransform units = new UnitTransform();
    private final int width;
    private final int height;
    private final double ratio;
    /** Where this canvas's device pixel (0, 0) lies on the surface: a layer's corner, else (0, 0). */
    private final int originX;
    private final int originY;

    CanvasState(CanvasRenderingContext2D context, int width, int height, double ratio, int originX, int originY) {
        this.state = new ContextState(context);
        this.text = new BrowserText(state);
        this.clip = new DeviceClip(state);
        this.width = width;
        this.height = height;
        this.ratio = ratio;
        this.originX = originX;
        this.originY = originY;
    }

    void resetTransform() {
        units.reset();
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
    public void fill(int colour) {
        style.fill(colour);
    }

    @Override
    public void noFill() {
        style.noFill();
    }

    @Override
    public void stroke(int colour) {
        style.stroke(colour);
    }

    @Override
    public void noStroke() {
        style.noStroke();
    }

    @Override
    public void strokeWeight(float weight) {
        style.weight(weight);
    }

    @Override
    public void strokeCap(int cap) {
        style.cap(cap);
    }

    @Override
    public void strokeJoin(int join) {
        style.join(join);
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
    public void pushMatrix() {
        units.push();
    }

    @Override
    public void popMatrix() {
        units.pop();
    }

    @Override
    public void translate(float x, float y) {
        units.translate(x, y);
    }

    @Override
    public void scale(float factor) {
        units.scale(factor);
    }

    /** Where canvas unit x lies in this canvas's device pixels. */
    double deviceX(float x) {
        return ratio * units.x(x) - originX;
    }

    double deviceY(float y) {
        return ratio * units.y(y) - originY;
    }

    /** Device pixels per canvas unit now. */
    double deviceScale() {
        return ratio * units.scale();
    }

    /** The transform as it is now, to draw a layer in the same units: scale, dx, dy. */
    float[] transform() {
        return units.get();
    }

    void setTransform(float[] transform) {
        units.set(transform);
    }
}
