package lagrange.sketch;

import java.io.File;
import java.util.List;
import lagrange.curve.SubdivisionCurve;
import lagrange.files.DataFiles;
import lagrange.mode.Area;
import lagrange.mode.Mode;
import lagrange.mode.Notice;
import lagrange.page.ProjectPage;
import lagrange.plot.FunctionPlot;
import processing.core.PApplet;

/**
 * The window: it hands each event to the current mode's model as plain numbers, and each frame
 * asks the mode's view to draw. TAB goes to the next mode; 'p' (or 'P') snaps a picture in every
 * mode, of a frame drawn without the sketch's notice, so that no picture shows an earlier snap's;
 * 'w' (or 'W') writes the project page, pictures/index.html, as {@code --page} does with no window.
 */
public class Sketch extends PApplet {

    static final int SIZE = 600;
    /** The grey level every frame starts from (white); the curve mode's press layer is filled with it too. */
    static final int BACKGROUND = 255;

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

    public static void main(String[] args) {
        if (List.of(args).contains(ProjectPage.ARGUMENT)) { // write the project page, with no window
            System.exit(ProjectPage.commandLine(new File("").getAbsoluteFile(), System.out, System.err));
        }
        PApplet.main(Sketch.class, args);
    }

    @Override
    public void settings() {
        size(SIZE, SIZE);
        smooth(4);
    }

    @Override
    public void setup() {
        Fonts fonts = new Fonts();
        File data = DataFiles.folder(sketchFile(""));
        header = new Header(data, this, fonts);
        surface.setTitle(header.title());
        snapshots = new Snapshots(sketchFile("pictures"));
        Area points = Header.freeArea(width, height, NumberedDisk.DIAMETER / 2);
        views = List.of(
                new FunctionPlotView(new FunctionPlot(width, points), fonts),
                new SubdivisionCurveView(new SubdivisionCurve(points), fonts),
                new AnimationView(AnimationView.model(width, height), fonts, width, height));
        // the one argument after the class name: a snapshot's or an example's JSON to open
        opener = new Opener(new File(data, "examples"), sketchFile("pictures"), views);
        if (args != null && args.length > 0) {
            show(opener.open(new File(args[0])));
        }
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
        background(BACKGROUND);
        View view = views.get(current);
        view.draw(g);
        String shown = notice.textAt(now).isEmpty() ? opening : notice.textAt(now);
        header.draw(g, current, views.size(), view, snapRequested ? "" : shown);
        if (snapRequested) {
            snapRequested = false;
            notice = new Notice(snapshots.snap(g, view.snapshot()), now);
        }
    }

    @Override
    public void mousePressed() {
        notice = Notice.NONE;
        opening = "";
        mode().press(mouseX, mouseY);
    }

    @Override
    public void mouseMoved() {
        mode().hover(mouseX, mouseY);
    }

    @Override
    public void mouseDragged() {
        mode().drag(mouseX, mouseY);
    }

    @Override
    public void mouseReleased() {
        mode().release();
    }

    @Override
    public void keyPressed() {
        notice = Notice.NONE;
        opening = "";
        if (key == TAB) {
            mode().release(); // a drag goes on in no mode but the one it began in
            current = (current + 1) % views.size();
        } else if (key == 'p' || key == 'P') {
            snapRequested = true;
        } else if (key == 'w' || key == 'W') {
            notice = new Notice(ProjectPage.write(sketchFile("")).message(), millis());
        } else if (key == 'o' || key == 'O') {
            show(opener.next());
        } else if (key != CODED) {
            mode().key(key, mouseX, mouseY);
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
