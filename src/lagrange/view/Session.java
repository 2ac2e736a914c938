package lagrange.view;

import java.io.File;
import java.util.List;
import lagrange.curve.SubdivisionCurve;
import lagrange.draw.Canvas;
import lagrange.draw.SvgCanvas;
import lagrange.files.JsonObject;
import lagrange.mode.Area;
import lagrange.mode.Mode;
import lagrange.mode.Notice;
import lagrange.plot.FunctionPlot;
import lagrange.samples.FunctionSamples;
import lagrange.view.animation.AnimationView;
import lagrange.view.curve.SubdivisionCurveView;
import lagrange.view.plot.FunctionPlotView;
import lagrange.view.samples.FunctionSamplesView;
import lagrange.window.Layout;

/**
 * The sketch as every shell runs it, the desktop's window and the browser's page alike: the four
 * views and their models, the lesson, the opener and the messages. A shell hands it each event as
 * plain numbers in its canvas's pixels and each key as a {@link Key}, and draws a frame when it
 * asks; what only a shell can do (save a picture, write the project page, pick a file) it does
 * itself. TAB goes to the next mode; 'p' snaps the next frame, drawn without the sketch's notice
 * so that no picture shows an earlier snap's; 'l' starts or leaves the lesson; 'h' hides or shows
 * the mode's panels beside the stage ({@link ModePanelsToggle}).
 */
public final class Session {

    /** A frame to keep: the data that made it, where its stage lay, and the same frame as SVG. */
    public record Shot(JsonObject data, Layout layout, String svg) {
    }

    private static final int SIZE = Layout.STAGE;

    private final List<View> views;
    private final Header header;
    private final Frame frame;
    private final LessonSession lesson;
    private final Opener opener;
    private final String lessonFolder;
    private final String shellKeys;
    private int current;
    private Notice notice = Notice.NONE;
    /** What the last opened file is (or why it did not open): shown until the next press or key. */
    private String opening = "";
    private boolean snapRequested;
    private final ModePanelsToggle modePanels = new ModePanelsToggle();
    private long lastMillis = -1;
    private boolean pressed;
    private double pointerX;
    private double pointerY;
    /** Where the stage lies: computed each frame, but kept while a button is held, so nothing moves under it. */
    private Layout layout = Layout.of(SIZE, SIZE, 0);

    /**
     * The sketch that reads {@code data} (the author, the examples, the lesson) and opens the
     * snapshots in {@code pictures}; 'l' starts the lesson in {@code lessonFolder}, and the
     * characters of {@code shellKeys} are left to the shell.
     */
    public Session(File data, File pictures, String lessonFolder, String shellKeys) {
        Fonts fonts = new Fonts();
        header = new Header(data, fonts);
        frame = new Frame(header, fonts);
        Area points = Header.freeArea(SIZE, SIZE, NumberedDisk.DIAMETER / 2);
        views = List.of(
                new FunctionPlotView(new FunctionPlot(SIZE, points), fonts),
                new SubdivisionCurveView(new SubdivisionCurve(points), fonts),
                new AnimationView(AnimationView.model(SIZE, SIZE), fonts, SIZE, SIZE),
                new FunctionSamplesView(new FunctionSamples(points), fonts));
        opener = new Opener(new File(data, "examples"), pictures, views);
        lesson = new LessonSession(fonts, opener, data, this::show);
        this.lessonFolder = lessonFolder;
        this.shellKeys = shellKeys;
    }

    /**
     * Draws one frame on {@code canvas}, {@code millis} after the shell started; when a snapshot
     * was asked for, this frame is drawn without the sketch's notice and returned to be kept,
     * else null.
     */
    public Shot draw(Canvas canvas, long millis) {
        mode().advance(lastMillis < 0 ? 0 : (millis - lastMillis) / 1000.0); // the real clock, whatever the frame rate
        lastMillis = millis;
        Frame.Content content = new Frame.Content(views.get(current), current, views.size(), messages(millis),
                lesson.panels(mode()), lesson.line(), modePanels.hidden());
        if (!pressed || layout.width() != canvas.width() || layout.height() != canvas.height()) {
            layout = frame.layout(canvas, content);
        }
        frame.draw(canvas, layout, content);
        if (!snapRequested) {
            return null;
        }
        snapRequested = false;
        // the same frame again as vector shapes, its texts measured as the canvas's were
        SvgCanvas vector = new SvgCanvas(canvas.width(), canvas.height(), canvas);
        frame.draw(vector, layout, content);
        return new Shot(snapshot(), layout, vector.svg());
    }

    /** The mode's message and the sketch's (a notice, or what opening did), as the header shows them. */
    public String messages(long millis) {
        String shown = notice.textAt(millis).isEmpty() ? opening : notice.textAt(millis);
        return Header.messages(mode().message(), snapRequested ? "" : shown);
    }

    public void press(double x, double y) {
        notice = Notice.NONE;
        opening = "";
        pressed = true;
        pointerX = x;
        pointerY = y;
        if (layout.onStage(x, y)) { // a press in the column or the letterbox is on no drawing
            mode().press(layout.stageX(x), layout.stageY(y));
        }
    }

    /** The pointer moved with no button down. */
    public void move(double x, double y) {
        pointerX = x;
        pointerY = y;
        if (layout.onStage(x, y)) {
            mode().hover(layout.stageX(x), layout.stageY(y));
        }
    }

    public void drag(double x, double y) {
        pointerX = x;
        pointerY = y;
        mode().drag(layout.stageX(x), layout.stageY(y));
    }

    public void release() {
        pressed = false;
        mode().release();
    }

    /** A key: true when the session did it, false for one of the shell's keys, which the shell then does. */
    public boolean key(Key typed) {
        notice = Notice.NONE;
        opening = "";
        char key = typed.key();
        if (lesson.key(typed, mode())) {
            return true;
        }
        if (key != Key.CODED && shellKeys.indexOf(key) >= 0) {
            return false;
        }
        if (key == 'l' || key == 'L') {
            lesson.toggle(lessonFolder);
        } else if (key == Key.TAB) {
            mode().release(); // a drag goes on in no mode but the one it began in
            current = (current + 1) % views.size();
        } else if (key == 'p' || key == 'P') {
            snapRequested = true;
        } else if (key == 'h' || key == 'H') {
            opening = modePanels.toggle(layout.wide());
        } else if (key != Key.CODED) {
            mode().key(key, layout.stageX(pointerX), layout.stageY(pointerY));
        } else if (arrow(typed.keyCode()) != null) {
            mode().arrow(arrow(typed.keyCode()));
        }
        return true;
    }

    private static Mode.Arrow arrow(int code) {
        return switch (code) {
            case Key.LEFT -> Mode.Arrow.LEFT;
            case Key.RIGHT -> Mode.Arrow.RIGHT;
            case Key.UP -> Mode.Arrow.UP;
            case Key.DOWN -> Mode.Arrow.DOWN;
            default -> null;
        };
    }

    /** Opens a file (a snapshot, an example, a state): what the opener says of it is shown, and its mode. */
    public String open(File file) {
        show(opener.open(file));
        return opening;
    }

    /** The next example, then the snapshots in pictures/, in turn. */
    public void openNext() {
        show(opener.next());
    }

    /** Starts the lesson in {@code folder}, as 'l' does. */
    public void startLesson(String folder) {
        lesson.start(folder);
    }

    /** Shows a message in the message line until the next press or key, as what opening did is shown. */
    public void say(String message) {
        opening = message;
    }

    /** Shows a notice for a few seconds from {@code millis}: where a snapshot went, the page written. */
    public void notice(String text, long millis) {
        notice = new Notice(text, millis);
    }

    private void show(Opener.Opened opened) {
        opening = opened.message();
        if (opened.view() >= 0) {
            mode().release();
            current = opened.view();
        }
    }

    private Mode mode() {
        return views.get(current).mode();
    }

    /** What a snapshot of the current state holds: the view's data, and the lesson's page when one is on. */
    public JsonObject snapshot() {
        JsonObject snapshot = views.get(current).snapshot();
        lesson.mark(snapshot);
        return snapshot;
    }

    /** The window's title: the author's. */
    public String title() {
        return header.title();
    }

    /** The status line the header shows under the mode's name. */
    public String status() {
        return views.get(current).status();
    }

    public String modeName() {
        return mode().name();
    }

    /** Which mode is shown, 0 to 3, and whether a lesson is on: the buttons a finger gets depend on both. */
    public int modeIndex() {
        return current;
    }

    public boolean inLesson() {
        return lesson.isOn();
    }

    /** Where the stage lies in the canvas now (its corner and scale, in the canvas's pixels). */
    public Layout layout() {
        return layout;
    }
}
