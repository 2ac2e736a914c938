package lagrange.web;

import java.io.File;
import java.io.FileInputStream;
import java.io.IOException;
import java.io.InputStream;
import lagrange.draw.Face;
import lagrange.draw.Picture;
import org.teavm.jso.browser.Performance;
import org.teavm.jso.browser.Window;
import org.teavm.jso.dom.events.EventListener;
import org.teavm.jso.dom.html.HTMLCanvasElement;
import org.teavm.jso.dom.html.HTMLDocument;

/**
 * The page's entry point: once the faces and the author's picture are ready, it sizes the
 * canvas to the window at the screen's device pixels, follows its resizes, hands the pointer to
 * the scene in its units and draws a frame at every animation frame. Every drawing goes
 * through {@link BrowserCanvas}.
 */
public final class Page {

    /** The faces the views draw in, as CSS names them: loaded before the first frame so that text is measured in them. */
    static final String FACES = String.join("|", new Face(Face.SANS, false, 14).css(),
            new Face(Face.SANS, true, 14).css(), new Face(Face.MONO, false, 14).css());

    private final HTMLCanvasElement element;
    private final ReferenceScene scene = new ReferenceScene();
    private Picture face;
    private BrowserCanvas canvas;
    private int frames;
    /** Where the 600 x 600 scene lies in the window: its scale and corner, in CSS pixels. */
    private double scale = 1;
    private double left;
    private double top;
    private int pressedPointer = -1;

    private Page(HTMLCanvasElement element) {
        this.element = element;
    }

    public static void main(String[] args) {
        HTMLCanvasElement element = (HTMLCanvasElement) HTMLDocument.current().getElementById("stage");
        new Page(element).start();
    }

    private void start() {
        double startedAt = Performance.now();
        Browser.whenFontsLoaded(FACES, () -> withFace(() -> {
            resize();
            Browser.onResize(this::resize);
            listen();
            Browser.note("readyMs", Performance.now() - startedAt);
            Window.requestAnimationFrame(this::frame);
        }));
    }

    /** Unpacks the bundled files, decodes the author's picture among them, if there is one, then goes on. */
    private void withFace(Browser.Callback then) {
        byte[] bytes = null;
        try {
            Browser.note("unpacked", Bundle.unpack(new File("").getAbsoluteFile()));
            File picture = new File("data/pic.jpg");
            if (picture.isFile()) {
                try (InputStream in = new FileInputStream(picture)) {
                    bytes = in.readAllBytes();
                }
            }
        } catch (IOException unreadable) {
            Browser.noteText("problem", unreadable.toString());
        }
        if (bytes == null) {
            then.run();
            return;
        }
        Picture undecoded = new Picture(bytes, "image/jpeg", 1, 1);
        byte[] file = bytes;
        Browser.decodeSize(undecoded.dataUrl(), (width, height) -> {
            face = width > 0 ? new Picture(file, "image/jpeg", width, height) : null;
            then.run();
        });
    }

    private void resize() {
        int width = Math.max(1, (int) Browser.viewportWidth());
        int height = Math.max(1, (int) Browser.viewportHeight());
        double ratio = Browser.devicePixelRatio();
        Browser.cssSize(element, width, height);
        element.setWidth((int) Math.round(width * ratio));
        element.setHeight((int) Math.round(height * ratio));
        canvas = new BrowserCanvas(element, width, height, ratio);
        scale = Math.min(width, height) / (double) ReferenceScene.SIZE;
        left = (width - scale * ReferenceScene.SIZE) / 2;
        top = (height - scale * ReferenceScene.SIZE) / 2;
    }

    private void listen() {
        element.addEventListener("pointerdown", (EventListener<Pointer>) pointer -> {
            if (pressedPointer < 0 && pointer.getIsPrimary()) {
                pressedPointer = pointer.getPointerId();
                Browser.capturePointer(element, pressedPointer);
                scene.press(sceneX(pointer), sceneY(pointer));
            }
            pointer.preventDefault();
        });
        element.addEventListener("pointermove", (EventListener<Pointer>) pointer -> {
            if (pointer.getPointerId() == pressedPointer) {
                scene.drag(sceneX(pointer), sceneY(pointer));
            }
        });
        EventListener<Pointer> release = pointer -> {
            if (pointer.getPointerId() == pressedPointer) {
                pressedPointer = -1;
            }
        };
        element.addEventListener("pointerup", release);
        element.addEventListener("pointercancel", release);
    }

    private double sceneX(Pointer pointer) {
        return (pointer.getClientX() - left) / scale;
    }

    private double sceneY(Pointer pointer) {
        return (pointer.getClientY() - top) / scale;
    }

    /** Draws every animation frame, as Processing's draw() runs every frame: a frame of this scene takes a millisecond or two. */
    private void frame(double time) {
        double before = Performance.now();
        canvas.beginFrame();
        canvas.background(255);
        canvas.translate((float) left, (float) top);
        canvas.scale((float) scale);
        scene.draw(canvas, face);
        Browser.noteDrawTime(Performance.now() - before);
        if (frames == 0) { // from the start of the page's navigation, as performance.now() counts
            Browser.note("firstFrameMs", Performance.now());
        }
        Browser.note("frames", ++frames);
        Window.requestAnimationFrame(this::frame);
    }
}
