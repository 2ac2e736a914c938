package lagrange.sketch;

import java.io.File;
import java.util.List;
import lagrange.curve.SubdivisionCurve;
import lagrange.files.DataFiles;
import lagrange.lesson.Lesson;
import lagrange.mode.Area;
import lagrange.mode.Mode;
import lagrange.mode.Notice;
import lagrange.page.ProjectPage;
import lagrange.plot.FunctionPlot;
import lagrange.view.Fonts;
import lagrange.view.Frame;
import lagrange.view.Header;
import lagrange.view.NumberedDisk;
import lagrange.view.Opener;
import lagrange.view.Presenter;
import lagrange.view.View;
import lagrange.view.animation.AnimationView;
import lagrange.view.curve.SubdivisionCurveView;
import lagrange.view.plot.FunctionPlotView;
import lagrange.view.samples.FunctionSamplesView;
import lagrange.window.Arguments;
import lagrange.window.Layout;
import processing.core.PApplet;
import lagrange.draw.SvgCanvas;
import lagrange.files.JsonObject;

/**
 * The window: it hands each event to the current mode's model as plain numbers in stage units,
 * and each frame asks the {@link Frame} to draw the mode's view on the stage, scaled into the
 * window as the {@link Layout} says, with its panels in the column. TAB goes to the next mode;
 * 'p' (or 'P') snaps a picture in every mode, of a frame drawn without the sketch's notice, so
 * that no picture shows an earlier snap's; 'w' (or 'W') writes the project page,
 * pictures/index.html, as {@code --page} does with no window.
 */
public class Sketch extends PApplet {

    /** The stage's side: the models', the files' and the tests' units. */
    public static final int SIZE = Layout.STAGE;

    private List<View> views;
    private int current;
    private Header header;
    private Snapshots snapshots;
    private Notice notice = Notice.NONE;
    /** 'p' was typed: the next frame is drawn without the notice and saved. */
    private boolean snapRequested;
    private int lastMillis;
    private Opener opener;
    /** What the last opened file is (or why it did not open): shown until the next press or key. */
    private String opening = "";
    private Arguments arguments;
    private Frame frame;
    private Presenter presenter;
    /** Where the data/ folder is, for the lecture's lesson. */
    private File data;
    /** Where the stage lies: computed each frame, but kept while a button is held, so nothing moves under it. */
    private Layout layout = Layout.of(SIZE, SIZE, 0);
    /** The window's graphics on the project's canvas, made again if Processing replaces them. */
    private ProcessingCanvas canvas;

    public static void main(String[] args) {
        Arguments arguments = null;
        try {
            arguments = Arguments.parse(List.of(args));
        } catch (IllegalArgumentException wrong) {
            System.err.println("lagrange-neville: " + wrong.getMessage());
            System.exit(2);
        }
        if (arguments.page()) { // write the project page, with no window
            System.exit(ProjectPage.commandLine(new File("").getAbsoluteFile(), System.out, System.err));
        }
        PApplet.main(Sketch.class, args);
    }

    @Override
    public void settings() {
        arguments = Arguments.parse(args == null ? List.of() : List.of(args));
        String renderer = ResizeSafeJava2D.class.getName(); // Java2D, whose window survives fast resizes
        if (arguments.present()) {
            if (arguments.display() > 0) {
                fullScreen(renderer, arguments.display());
            } else {
                fullScreen(renderer);
            }
        } else {
            size(arguments.width(), arguments.height(), renderer);
        }
        smooth(4);
    }

    @Override
    public void setup() {
        Fonts fonts = new Fonts();
        data = DataFiles.folder(sketchFile(""));
        header = new Header(data, fonts);
        surface.setTitle(header.title());
        surface.setResizable(true);
        // a frame made resizable once shown loses the keyboard (seen under Xvfb): give it back
        if (surface.getNative() instanceof java.awt.Component canvas) {
            java.awt.EventQueue.invokeLater(() -> {
                java.awt.Window window = javax.swing.SwingUtilities.getWindowAncestor(canvas);
                if (window != null) {
                    window.toFront();
                    window.requestFocus();
                }
                canvas.requestFocus();
            });
        }
        frame = new Frame(header, fonts);
        snapshots = new Snapshots(sketchFile("pictures"));
        Area points = Header.freeArea(SIZE, SIZE, NumberedDisk.DIAMETER / 2);
        views = List.of(
                new FunctionPlotView(new FunctionPlot(SIZE, points), fonts),
                new SubdivisionCurveView(new SubdivisionCurve(points), fonts),
                new AnimationView(AnimationView.model(SIZE, SIZE), fonts, SIZE, SIZE),
                new FunctionSamplesView(new lagrange.samples.FunctionSamples(points), fonts));
        // the one argument after the class name: a snapshot's or an example's JSON to open
        opener = new Opener(new File(data, "examples"), sketchFile("pictures"), views);
        presenter = new Presenter(fonts);
        arguments.file().ifPresent(file -> show(opener.open(new File(file))));
        arguments.lesson().ifPresent(this::startLesson);
    }

    /** Starts the lesson in {@code folder}: the lecture's (data/lesson/, file by file) or another folder. */
    private void startLesson(String folder) {
        List<File> pages = folder.equals(Arguments.LECTURE_LESSON)
                ? DataFiles.jsonFiles(data, Arguments.LECTURE_LESSON) : Lesson.pagesIn(new File(folder));
        showPage(presenter.start(pages, folder, opener));
    }

    /** Goes to a lesson page's mode; its message only when it says something beyond the page's own line. */
    private void showPage(Opener.Opened opened) {
        show(opened.message().startsWith("opened ") ? new Opener.Opened(opened.view(), "") : opened);
    }

    /** The lesson's keys while one is on: true when the key was one of them. */
    private boolean lessonKey() {
        if (!presenter.isOn()) {
            return false;
        }
        int direction = Presenter.direction(key, keyCode);
        if (direction != 0) {
            mode().release();
            showPage(presenter.step(direction, opener));
            return true;
        }
        if (key == ENTER || key == RETURN) {
            presenter.toggleReveal();
            return true;
        }
        return false;
    }

    /** Says what opening a file did, and goes to its mode if it opened. */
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

    @Override
    public void draw() {
        // the clock of the animation is the real one, whatever the frame rate
        int now = millis();
        mode().advance((now - lastMillis) / 1000.0);
        lastMillis = now;
        View view = views.get(current);
        String shown = notice.textAt(now).isEmpty() ? opening : notice.textAt(now);
        Frame.Content content = new Frame.Content(view, current, views.size(),
                Header.messages(mode().message(), snapRequested ? "" : shown),
                presenter.isOn() ? List.of(presenter.panel(mode())) : List.of(),
                presenter.isOn() ? presenter.line() : "");
        if (canvas == null || !canvas.draws(g)) {
            canvas = new ProcessingCanvas(g);
        }
        if (!mousePressed || layout.width() != width || layout.height() != height) {
            layout = frame.layout(canvas, content);
        }
        frame.draw(canvas, layout, content);
        if (snapRequested) {
            snapRequested = false;
            JsonObject data = view.snapshot();
            if (presenter.isOn()) { // so that snapping every page gives a printable set
                data.put("lesson", presenter.json());
                if (!presenter.title().isEmpty()) {
                    data.put("title", presenter.title());
                }
            }
            // the same frame again as vector shapes, its texts measured as the window's were
            SvgCanvas vector = new SvgCanvas(width, height, canvas);
            frame.draw(vector, layout, content);
            notice = new Notice(snapshots.snap(g, data, layout, pixelDensity, vector.svg()), now);
        }
    }

    @Override
    public void mousePressed() {
        notice = Notice.NONE;
        opening = "";
        // a press in the column or the letterbox is on no drawing
        if (layout.onStage(mouseX, mouseY)) {
            mode().press(layout.stageX(mouseX), layout.stageY(mouseY));
        }
    }

    @Override
    public void mouseMoved() {
        if (layout.onStage(mouseX, mouseY)) {
            mode().hover(layout.stageX(mouseX), layout.stageY(mouseY));
        }
    }

    @Override
    public void mouseDragged() {
        mode().drag(layout.stageX(mouseX), layout.stageY(mouseY));
    }

    @Override
    public void mouseReleased() {
        mode().release();
    }

    @Override
    public void keyPressed() {
        notice = Notice.NONE;
        opening = "";
        if (lessonKey()) {
            return;
        }
        if (key == 'l' || key == 'L') {
            if (presenter.isOn()) {
                presenter.leave();
            } else {
                startLesson(arguments.lesson().orElse(Arguments.LECTURE_LESSON));
            }
        } else if (key == TAB) {
            mode().release(); // a drag goes on in no mode but the one it began in
            current = (current + 1) % views.size();
        } else if (key == 'p' || key == 'P') {
            snapRequested = true;
        } else if (key == 'w' || key == 'W') {
            notice = new Notice(ProjectPage.write(sketchFile(""), System.out).message(), millis()); // and on the console
        } else if (key == 'o' || key == 'O') {
            show(opener.next());
        } else if (key != CODED) {
            mode().key(key, layout.stageX(mouseX), layout.stageY(mouseY));
        } else if (arrow(keyCode) != null) {
            mode().arrow(arrow(keyCode));
        }
    }

    private static Mode.Arrow arrow(int code) {
        return switch (code) {
            case LEFT -> Mode.Arrow.LEFT;
            case RIGHT -> Mode.Arrow.RIGHT;
            case UP -> Mode.Arrow.UP;
            case DOWN -> Mode.Arrow.DOWN;
            default -> null;
        };
    }
}
