package lagrange.web;

import lagrange.draw.Picture;
import org.teavm.jso.canvas.CanvasRenderingContext2D;
import org.teavm.jso.dom.html.HTMLCanvasElement;

/**
 * The project's canvas on an HTML canvas's 2D context, in its logical (CSS) pixels, drawn at
 * the screen's device pixels so that it is sharp at any {@code devicePixelRatio}: the drawing
 * calls, each on the context with the current transform, in the styles {@link CanvasState} keeps.
 * Strokes, caps and joins are Processing's; text is laid out by {@link BrowserText}.
 */
public final class BrowserCanvas extends CanvasState {

    private static final double FULL_TURN = 2 * Math.PI;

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
        super(context, width, height, ratio, originX, originY);
        this.pictures = pictures;
    }

    /** A frame starts at the identity transform, with no clip; styles stay, as in Processing. */
    public void beginFrame() {
        noClip();
        resetTransform();
    }

    @Override
    public void background(int colour) {
        clip.without(() -> {
            CanvasRenderingContext2D context = state.context();
            HTMLCanvasElement element = context.getCanvas();
            state.transform(1, 0, 0);
            context.clearRect(0, 0, element.getWidth(), element.getHeight());
            state.fillStyle(CssColour.of(colour));
            context.fillRect(0, 0, element.getWidth(), element.getHeight());
        });
    }

    @Override
    public void line(float x1, float y1, float x2, float y2) {
        if (!style.stroked()) {
            return;
        }
        CanvasRenderingContext2D context = place();
        context.beginPath();
        context.moveTo(x1, y1);
        context.lineTo(x2, y2);
        style.strokePath(state);
    }

    @Override
    public void rect(float x, float y, float width, float height) {
        CanvasRenderingContext2D context = place();
        context.beginPath();
        context.rect(x, y, width, height);
        style.paint(state);
    }

    @Override
    public void ellipse(float x, float y, float width, float height) {
        CanvasRenderingContext2D context = place();
        context.beginPath();
        context.ellipse(x, y, Math.abs(width) / 2, Math.abs(height) / 2, 0, 0, FULL_TURN);
        style.paint(state);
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
        style.paint(state);
    }

    @Override
    public void text(String line, float x, float y) {
        place();
        text.draw(line, x, y, CssColour.of(style.fillColour()));
    }

    @Override
    public void clip(float x, float y, float width, float height) {
        double size = deviceScale();
        clip.set(new double[] {deviceX(Math.min(x, x + width)), deviceY(Math.min(y, y + height)),
                size * Math.abs(width), size * Math.abs(height)});
    }

    @Override
    public void noClip() {
        clip.clear();
    }

    @Override
    public void image(Picture picture, float sx, float sy, float sw, float sh, float x, float y, float width, float height) {
        CanvasRenderingContext2D context = place();
        pictures.draw(context, picture, sx, sy, sw, sh, x, y, width, height);
    }

    @Override
    public Layer newLayer() {
        return new BrowserLayer(pictures);
    }

    /** The context, with the current transform set on it. */
    private CanvasRenderingContext2D place() {
        state.transform(deviceScale(), deviceX(0), deviceY(0));
        return state.context();
    }

}
