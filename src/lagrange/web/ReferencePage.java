package lagrange.web;

import lagrange.draw.Picture;
import org.teavm.jso.browser.Performance;
import org.teavm.jso.browser.Window;
import org.teavm.jso.dom.events.EventListener;

/**
 * The page as index.html?reference shows it: the lecture's Part A ({@link ReferenceScene}) on
 * the 600 x 600 stage scaled into the window, a press selecting and a drag moving a point,
 * drawn every animation frame. The reference frame benchmarks measure every mode against, in
 * the same page, and the proof of the canvas's chain apart from the sketch.
 */
final class ReferencePage {

    private final Surface surface;
    private final ReferenceScene scene = new ReferenceScene();
    private final Picture face;
    private int frames;
    private double scale = 1;
    private double left;
    private double top;
    private int pressedPointer = -1;

    ReferencePage(Surface surface, Picture face) {
        this.surface = surface;
        this.face = face;
    }

    void start() {
        fit();
        Browser.onResize(this::fit);
        listen();
        Window.requestAnimationFrame(this::frame);
    }

    private void fit() {
        surface.fit(0);
        BrowserCanvas canvas = surface.canvas();
        scale = Math.min(canvas.width(), canvas.height()) / (double) ReferenceScene.SIZE;
        left = (canvas.width() - scale * ReferenceScene.SIZE) / 2;
        top = (canvas.height() - scale * ReferenceScene.SIZE) / 2;
    }

    private void listen() {
        surface.element.addEventListener("pointerdown", (EventListener<Pointer>) pointer -> {
            if (pressedPointer < 0 && pointer.getIsPrimary()) {
                pressedPointer = pointer.getPointerId();
                Browser.capturePointer(surface.element, pressedPointer);
                scene.press(sceneX(pointer), sceneY(pointer));
            }
            pointer.preventDefault();
        });
        surface.element.addEventListener("pointermove", (EventListener<Pointer>) pointer -> {
            if (pointer.getPointerId() == pressedPointer) {
                scene.drag(sceneX(pointer), sceneY(pointer));
            }
        });
        EventListener<Pointer> release = pointer -> {
            if (pointer.getPointerId() == pressedPointer) {
                pressedPointer = -1;
            }
        };
        surface.element.addEventListener("pointerup", release);
        surface.element.addEventListener("pointercancel", release);
    }

    private double sceneX(Pointer pointer) {
        return (pointer.getClientX() - left) / scale;
    }

    private double sceneY(Pointer pointer) {
        return (pointer.getClientY() - top) / scale;
    }

    private void frame(double time) {
        BrowserCanvas canvas = surface.canvas();
        double before = Performance.now();
        canvas.beginFrame();
        canvas.background(255);
        canvas.translate((float) left, (float) top);
        canvas.scale((float) scale);
        scene.draw(canvas, face);
        Page.drawn(++frames, Performance.now() - before);
        Window.requestAnimationFrame(this::frame);
    }
}
