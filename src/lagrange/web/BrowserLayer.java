package lagrange.web;

import java.util.Arrays;
import java.util.function.Consumer;
import lagrange.draw.Canvas;
import org.teavm.jso.canvas.CanvasRenderingContext2D;
import org.teavm.jso.dom.html.HTMLCanvasElement;
import org.teavm.jso.dom.html.HTMLDocument;

/**
 * A layer of a {@link BrowserCanvas}: an offscreen HTML canvas at the surface's device pixels,
 * drawn once and copied each frame with {@code drawImage} at a whole device pixel, one to one.
 * It is drawn with the surface's own transform less that whole-pixel corner, so that every edge
 * falls on the same fraction of a pixel as when drawn directly, and is antialiased alike: the
 * copy is the same pixels at any {@code devicePixelRatio}, which is why this layer, unlike the
 * window's, copies at a density above 1 too.
 */
final class BrowserLayer implements Canvas.Layer {

    private final Pictures pictures;
    private HTMLCanvasElement offscreen;
    /** What the offscreen was drawn for: left, top, width, height in device pixels, then scale, dx, dy. */
    private double[] drawnFor;

    BrowserLayer(Pictures pictures) {
        this.pictures = pictures;
    }

    @Override
    public boolean copy(Canvas canvas, float x, float y, float width, float height, boolean stale, Consumer<Canvas> still) {
        if (!(canvas instanceof BrowserCanvas surface)) {
            return false;
        }
        int left = (int) Math.floor(surface.deviceX(x));
        int top = (int) Math.floor(surface.deviceY(y));
        // the whole pixels the rectangle covers, one more each way, as the window's layer does
        int pixelsWide = (int) Math.ceil(surface.deviceX(x + width)) - left + 1;
        int pixelsHigh = (int) Math.ceil(surface.deviceY(y + height)) - top + 1;
        if (pixelsWide < 1 || pixelsHigh < 1) {
            return true;
        }
        float[] transform = surface.transform();
        double[] placement = {left, top, pixelsWide, pixelsHigh, transform[0], transform[1], transform[2]};
        if (stale || offscreen == null || !Arrays.equals(placement, drawnFor)) {
            redraw(surface, placement, transform, still);
            drawnFor = placement;
        }
        CanvasRenderingContext2D context = surface.state.context();
        surface.state.transform(1, 0, 0);
        context.drawImage(offscreen, left, top);
        return true;
    }

    private void redraw(BrowserCanvas surface, double[] placement, float[] transform, Consumer<Canvas> still) {
        if (offscreen == null) {
            offscreen = (HTMLCanvasElement) HTMLDocument.current().createElement("canvas");
        }
        int left = (int) placement[0];
        int top = (int) placement[1];
        offscreen.setWidth((int) placement[2]); // also clears it, whatever its size was
        offscreen.setHeight((int) placement[3]);
        BrowserCanvas layer = new BrowserCanvas((CanvasRenderingContext2D) offscreen.getContext("2d"),
                surface.width(), surface.height(), surface.ratio(), left, top, pictures);
        layer.background(255); // opaque: the copy replaces the frame's white ground
        layer.setTransform(transform);
        still.accept(layer);
        layer.noClip();
    }
}
