package lagrange.web;

import java.io.File;
import java.util.List;
import lagrange.curve.SubdivisionCurve;
import lagrange.draw.Canvas;
import lagrange.draw.SvgCanvas;
import lagrange.files.DataFiles;
import lagrange.files.JsonObject;
import lagrange.mode.Area;
import lagrange.mode.Mode;
import lagrange.mode.Notice;
import lagrange.plot.FunctionPlot;
import lagrange.samples.FunctionSamples;
import lagrange.view.Fonts;
import lagrange.view.Frame;
import lagrange.view.Header;
import lagrange.view.NumberedDisk;
import lagrange.view.Opener;
import lagrange.view.View;
import lagrange.view.animation.AnimationView;
import lagrange.view.curve.SubdivisionCurveView;
import lagrange.view.plot.FunctionPlotView;
import lagrange.view.samples.FunctionSamplesView;
import lagrange.window.Layout;

/**
 * The sketch as the page runs it, in pure Java, as the desktop's PApplet runs it: the same four
 * views and models, the same frame, header, lesson and opener, reading data/ and writing
 * pictures/ through java.io.File (in the page, TeaVM's in-memory file system, which
 * {@link Bundle} fills). Every event arrives as plain numbers in the canvas's pixels, and what
 * only the page can do (download, pick a file, copy a link) goes back as a {@link Request}.
 */
public final class WebSketch {

    /** What the page must do after a key, beyond what the sketch did. */
    public enum Request { NONE, PICK_FILE, COPY_LINK }

    /** The page's own keys, which the desktop has no use for: the next example, the state's link. */
    public static final char NEXT_EXAMPLE = 'x';

    private static final int SIZE = Layout.STAGE;

    private final List<View> views;
    private final Header header;
    private final Frame frame;
    private final WebLesson lesson;
    private final Opener opener;
    private final File data;
    private final WebSnapshots snapshots;
    private int current;
    private Notice notice = Notice.NONE;
    /** What the last opened file is (or why it did not open): shown until the next press or key. */
    private String opening = "";
    private boolean snapRequested;
    private long lastMillis = -1;
    private boolean pressed;
    private double pointerX;
    private double pointerY;
    /** Where the stage lies: computed each frame, but kept while a button is held, so nothing moves under it. */
    private Layout layout = Layout.of(SIZE, SIZE, 0);

    /** The sketch of the folder {@code working}, whose data/ it reads and whose pictures/ it numbers snapshots in. */
    public WebSketch(File working) {
        Fonts fonts = new Fonts();
        data = new File(working, DataFiles.FOLDER);
        header = new Header(data, fonts);
        frame = new Frame(header, fonts);
        File pictures = new File(working, "pictures");
        snapshots = new WebSnapshots(pictures);
        Area points = Header.freeArea(SIZE, SIZE, NumberedDisk.DIAMETER / 2);
        views = List.of(
                new FunctionPlotView(new FunctionPlot(SIZE, points), fonts),
                new SubdivisionCurveView(new SubdivisionCurve(points), fonts),
                new AnimationView(AnimationView.model(SIZE, SIZE), fonts, SIZE, SIZE),
                new FunctionSamplesView(new FunctionSamples(points), fonts));
        opener = new Opener(new File(data, "examples"), pictures, views);
        lesson = new WebLesson(fonts, opener, data, this::show);
    }

    /** The page's title, as the window's: the author's title. */
    public String title() {
        return header.title();
    }

    /**
     * Draws one frame on {@code canvas}, {@code millis} after the page started; when a snapshot
     * was asked for, this frame is drawn without the sketch's notice and returned as the
     * snapshot to download (its JSON says where the stage lies at {@code ratio} device pixels a
     * pixel), else null.
     */
    public WebSnapshots.Snap draw(Canvas canvas, long millis, double ratio) {
        mode().advance(lastMillis < 0 ? 0 : (millis - lastMillis) / 1000.0); // the real clock, whatever the frame rate
        lastMillis = millis;
        Frame.Content content = content(millis);
        if (!pressed || layout.width() != canvas.width() || layout.height() != canvas.height()) {
            layout = frame.layout(canvas, content);
        }
        frame.draw(canvas, layout, content);
        if (!snapRequested) {
            return null;
        }
        snapRequested = false;
        // the same frame again as vector shapes, its texts measured as the page's were
        SvgCanvas vector = new SvgCanvas(canvas.width(), canvas.height(), canvas);
        frame.draw(vector, layout, content);
        WebSnapshots.Snap snap = snapshots.snap(snapshot(), layout, ratio, vector.svg());
        notice = new Notice(snap.message(), millis);
        return snap;
    }

    private Frame.Content content(long millis) {
        return new Frame.Content(views.get(current), current, views.size(), messages(millis),
                lesson.panels(mode()), lesson.line());
    }

    /** The mode's message and the sketch's (a notice, or what opening did), as the header shows them. */
    public String messages(long millis) {
        String shown = notice.textAt(millis).isEmpty() ? opening : notice.textAt(millis);
        return Header.messages(mode().message(), snapRequested ? "" : shown);
    }

    /** The status line the header shows under the mode's name. */
    public String status() {
        return views.get(current).status();
    }

    /** What a snapshot of the current state holds: the view's data, and the lesson's page when one is on. */
    public JsonObject snapshot() {
        JsonObject snapshot = views.get(current).snapshot();
        lesson.mark(snapshot);
        return snapshot;
    }

    /** Where the stage lies in the canvas now (its corner and scale, in the canvas's pixels). */
    public Layout layout() {
        return layout;
    }

    /** Which mode is shown, 0 to 3, and whether a lesson is on: the buttons a finger gets depend on both. */
    public int modeIndex() {
        return current;
    }

    public boolean inLesson() {
        return lesson.isOn();
    }

    public String modeName() {
        return mode().name();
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

    /** A key, as the desktop's keyPressed takes it; what the page must then do. */
    public Request key(Key typed, long millis) {
        notice = Notice.NONE;
        opening = "";
        char key = typed.key();
        if (lesson.key(typed, mode())) {
            return Request.NONE;
        }
        if (key == 'l' || key == 'L') {
            lesson.toggle();
        } else if (key == Key.TAB) {
            mode().release(); // a drag goes on in no mode but the one it began in
            current = (current + 1) % views.size();
        } else if (key == 'p' || key == 'P') {
            snapRequested = true;
        } else if (key == 'w' || key == 'W') {
            notice = new Notice("the project page is written by the sketch on a desktop (w or --page); here p downloads each snapshot", millis);
        } else if (key == 'o' || key == 'O') {
            return Request.PICK_FILE;
        } else if (key == NEXT_EXAMPLE) {
            show(opener.next());
        } else if (key == TouchKeys.LINK) {
            return Request.COPY_LINK;
        } else if (key != Key.CODED) {
            mode().key(key, layout.stageX(pointerX), layout.stageY(pointerY));
        } else if (arrow(typed.keyCode()) != null) {
            mode().arrow(arrow(typed.keyCode()));
        }
        return Request.NONE;
    }

    /** Opens a file (picked, dropped, or a link's state written to one): what the desktop's opener says of it. */
    public String open(File file) {
        show(opener.open(file));
        return opening;
    }

    /** Shows a message in the message line until the next press or key, as what opening did is shown. */
    public void say(String message) {
        opening = message;
    }

    /** Shows a notice for a few seconds, as the desktop says where a snapshot went. */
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

    private static Mode.Arrow arrow(int code) {
        return switch (code) {
            case Key.LEFT -> Mode.Arrow.LEFT;
            case Key.RIGHT -> Mode.Arrow.RIGHT;
            case Key.UP -> Mode.Arrow.UP;
            case Key.DOWN -> Mode.Arrow.DOWN;
            default -> null;
        };
    }
}
