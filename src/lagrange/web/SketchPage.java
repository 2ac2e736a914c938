package lagrange.web;

import java.io.File;
import java.io.FileOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.util.Base64;
import lagrange.files.ReadProblem;
import lagrange.files.StateLink;
import lagrange.view.Key;
import lagrange.view.Session;
import lagrange.window.Layout;
import org.teavm.jso.browser.Performance;
import org.teavm.jso.browser.Window;
import org.teavm.jso.dom.events.EventListener;
import org.teavm.jso.dom.events.KeyboardEvent;

/**
 * The sketch in the page: the browser's events handed to {@link WebSketch} as the desktop's
 * are to its models (the pointer in the canvas's CSS pixels, captured while a button or finger
 * is down so that a drag leaving the canvas goes on; each key as the desktop's key), a frame
 * drawn at every animation frame, and what only a page does: downloads, the file picker and a
 * dropped file, the state's link, the words for a screen reader, the buttons for a finger.
 */
final class SketchPage {

    /** The name a link's state is opened under, as a file's name is: "opened the link: ...". */
    static final String LINK_NAME = "the link";

    private final Surface surface;
    private final WebSketch sketch;
    private final Session session;
    private final Spoken spoken = new Spoken();
    private final ButtonRow buttons;
    private final double startedAt = Performance.now();
    private int frames;
    private int pressedPointer = -1;
    /** When the canvas's text alternative is made again next. */
    private long nextLabel;
    private static final long LABEL_EVERY_MILLIS = 250;

    SketchPage(Surface surface) {
        this.surface = surface;
        this.sketch = new WebSketch(Page.WORKING);
        this.session = sketch.session();
        this.buttons = new ButtonRow(index -> key(buttons().key(index)));
    }

    private ButtonRow buttons() {
        return buttons;
    }

    void start() {
        spoken.title(session.title());
        PageFiles.listen(PageFiles.MOST_READ, this::given);
        openLink(PageFiles.hash());
        PageFiles.onHashChange(this::openLink);
        buttons.update(session.modeIndex(), session.inLesson());
        surface.fit(ButtonRow.height());
        listen();
        Window.requestAnimationFrame(this::frame);
    }

    private long millis() {
        return (long) (Performance.now() - startedAt);
    }

    private void listen() {
        surface.element.addEventListener("pointerdown", (EventListener<Pointer>) pointer -> {
            pointer.preventDefault();
            if (pressedPointer >= 0 || !pointer.getIsPrimary()) {
                return; // a second finger is no second drag
            }
            pressedPointer = pointer.getPointerId();
            Browser.capturePointer(surface.element, pressedPointer);
            Browser.focus(surface.element);
            session.press(pointer.getClientX(), pointer.getClientY());
        });
        surface.element.addEventListener("pointermove", (EventListener<Pointer>) pointer -> {
            if (pointer.getPointerId() == pressedPointer) {
                session.drag(pointer.getClientX(), pointer.getClientY());
            } else if (pressedPointer < 0 && "mouse".equals(pointer.getPointerType())) {
                session.move(pointer.getClientX(), pointer.getClientY());
            }
        });
        EventListener<Pointer> release = pointer -> {
            if (pointer.getPointerId() == pressedPointer) {
                pressedPointer = -1;
                session.release();
                if (!"mouse".equals(pointer.getPointerType()) && buttons.show()) {
                    buttons.update(session.modeIndex(), session.inLesson()); // a finger needs the keys' buttons
                }
            }
        };
        surface.element.addEventListener("pointerup", release);
        surface.element.addEventListener("pointercancel", release);
        Window.current().addEventListener("keydown", (EventListener<KeyboardEvent>) event -> {
            Key typed = Key.fromBrowser(event.getKey(), event.isCtrlKey() || event.isMetaKey() || event.isAltKey());
            if (typed != null) {
                event.preventDefault(); // TAB would leave the canvas, SPACE scroll, BACKSPACE go back
                key(typed);
            }
        });
    }

    private void key(Key typed) {
        try {
            switch (sketch.key(typed, millis())) {
                case PICK_FILE -> PageFiles.pick();
                case COPY_LINK -> copyLink();
                default -> {
                }
            }
        } catch (RuntimeException failed) {
            Browser.problem(failed);
        }
    }

    private void copyLink() {
        String link = PageFiles.address() + "#" + StateLink.encode(session.snapshot().toString());
        Browser.noteText("link", link);
        // in the address bar too, without opening it again: bookmarked or copied from there, it is the same link
        Browser.replaceHash(link.substring(link.indexOf('#')));
        PageFiles.copy(link, done -> session.notice(done
                ? "copied the link to this state (" + link.length() + " characters): paste it to share what you see"
                : "the browser let no link be copied: it is in the address bar", millis()));
    }

    /** A file the user picked or dropped: written into the page's files under its own name, then opened as a file is. */
    private void given(String name, String base64) {
        try {
            open(name, base64);
        } catch (RuntimeException failed) {
            Browser.problem(failed);
        }
    }

    private void open(String name, String base64) {
        String safe = name.replace('/', '_').replace('\\', '_');
        File file = new File(Page.WORKING, safe.isEmpty() ? "file.json" : safe);
        try (OutputStream out = new FileOutputStream(file)) {
            out.write(Base64.getDecoder().decode(base64));
        } catch (IOException | IllegalArgumentException unwritten) {
            session.say("cannot open " + name + ": it could not be read in the page; nothing changed");
            return;
        }
        session.open(new File(file.getName()));
    }

    /** Opens the state a link holds after '#' (none when empty); a bad link is refused in the usual words. */
    private void openLink(String hash) {
        if (hash.isEmpty()) {
            return;
        }
        try {
            openState(hash);
        } catch (RuntimeException failed) {
            Browser.problem(failed);
        }
    }

    private void openState(String hash) {
        try {
            String json = StateLink.decode(hash);
            try (OutputStream out = new FileOutputStream(new File(Page.WORKING, LINK_NAME))) {
                out.write(json.getBytes(java.nio.charset.StandardCharsets.UTF_8));
            }
            session.open(new File(LINK_NAME));
        } catch (ReadProblem problem) {
            session.say("cannot open " + LINK_NAME + ": " + problem.getMessage() + "; nothing changed");
        } catch (IOException unwritten) {
            session.say("cannot open " + LINK_NAME + ": it could not be kept in the page; nothing changed");
        }
    }

    /** Draws a frame, and asks for the next even when this one failed: one bad frame must not stop the page. */
    private void frame(double time) {
        try {
            draw();
        } catch (RuntimeException failed) {
            Browser.problem(failed);
        }
        Window.requestAnimationFrame(this::frame);
    }

    private void draw() {
        if (surface.stale(ButtonRow.height())) {
            surface.fit(ButtonRow.height());
        }
        BrowserCanvas canvas = surface.canvas();
        long now = millis();
        double before = Performance.now();
        canvas.beginFrame();
        WebSnapshots.Snap snap = sketch.draw(canvas, now, surface.ratio());
        Page.drawn(++frames, Performance.now() - before);
        Layout layout = session.layout(); // for tests: where a stage unit is in the canvas's pixels
        Browser.noteStage(layout.stageX(), layout.stageY(), layout.scale());
        if (snap != null) { // this frame, drawn without the notice, is the picture
            PageFiles.downloadPicture(surface.element, snap.pictureName());
            PageFiles.download(snap.jsonName(), "application/json", snap.json());
            PageFiles.download(snap.svgName(), "image/svg+xml", snap.svg());
            Browser.noteText("snapJson", snap.json());
        }
        spoken.status(session.modeName() + ": " + session.status().replace('\n', ' '));
        spoken.message(session.messages(now).replace('\n', ' '));
        if (now >= nextLabel) { // a few times a second: a snapshot is more than a frame needs
            spoken.label(TextAlternative.of(session.modeName(), session.status(), session.snapshot()));
            nextLabel = now + LABEL_EVERY_MILLIS;
        }
        buttons.update(session.modeIndex(), session.inLesson());
    }
}
