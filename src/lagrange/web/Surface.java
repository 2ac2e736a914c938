package lagrange.web;

import org.teavm.jso.dom.html.HTMLCanvasElement;

/**
 * The page's canvas, as wide as the window and as high as it less what is shown below it (the
 * row of buttons), at the screen's device pixels: its CSS size is the window's in CSS pixels,
 * its own size that times {@code devicePixelRatio}, so that every stroke and glyph is drawn at
 * the screen's resolution, never scaled up. Fitted again on every resize.
 */
final class Surface {

    final HTMLCanvasElement element;
    private BrowserCanvas canvas;
    private double ratio = 1;

    Surface(HTMLCanvasElement element) {
        this.element = element;
    }

    /** Sizes the canvas to the window, less {@code below} CSS pixels at the bottom. */
    void fit(double below) {
        int width = Math.max(1, (int) Browser.viewportWidth());
        int height = Math.max(1, (int) Math.floor(Browser.viewportHeight() - below));
        ratio = Browser.devicePixelRatio();
        Browser.cssSize(element, width, height);
        element.setWidth((int) Math.round(width * ratio));
        element.setHeight((int) Math.round(height * ratio));
        canvas = new BrowserCanvas(element, width, height, ratio);
    }

    BrowserCanvas canvas() {
        return canvas;
    }

    double ratio() {
        return ratio;
    }

    /** Whether the window's size or density changed since the last {@link #fit}. */
    boolean stale(double below) {
        return canvas == null || ratio != Browser.devicePixelRatio() || canvas.width() != (int) Browser.viewportWidth()
                || canvas.height() != Math.max(1, (int) Math.floor(Browser.viewportHeight() - below));
    }
}
