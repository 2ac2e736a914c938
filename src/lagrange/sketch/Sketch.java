package lagrange.sketch;

import java.io.File;
import java.util.List;
import lagrange.animation.AnimationModel;
import lagrange.curve.SubdivisionCurve;
import lagrange.files.DataFiles;
import lagrange.mode.Area;
import lagrange.mode.Mode;
import lagrange.plot.FunctionPlot;
import processing.core.PApplet;

/**
 * The window: it hands each event to the current mode's model as plain numbers, and each frame
 * asks the mode's view to draw. TAB goes to the next mode; 'p' snaps a picture in every mode.
 */
public class Sketch extends PApplet {

    static final int SIZE = 600;

    private List<View> views;
    private int current;
    private Header header;
    private Snapshots snapshots;
    private String notice = "";
    private int lastMillis;
    private Opener opener;

    public static void main(String[] args) {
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
        surface.setTitle(header.title);
        snapshots = new Snapshots(sketchFile("pictures"));
        Area points = Header.freeArea(width, height, NumberedDisk.DIAMETER / 2);
        views = List.of(
                new FunctionPlotView(new FunctionPlot(width, points), fonts),
                new SubdivisionCurveView(new SubdivisionCurve(points), fonts),
                new AnimationView(new AnimationModel(AnimationView.keyframeArea(width, height)), fonts, width, height));
        // the one argument after the class name: a snapshot's or an example's JSON to open
        opener = new Opener(new File(data, "examples"), sketchFile("pictures"), views);
        if (args != null && args.length > 0) {
            show(opener.open(new File(args[0])));
        }
    }

    /** Says what opening a file did, and goes to its mode if it opened. */
    private void show(Opener.Opened opened) {
        notice = opened.message();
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
        background(255);
        views.get(current).draw(g);
        header.draw(g, current, views.size(), views.get(current), notice);
    }

    @Override
    public void mousePressed() {
        notice = "";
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
        notice = "";
        if (key == TAB) {
            mode().release(); // a drag goes on in no mode but the one it began in
            current = (current + 1) % views.size();
        } else if (key == 'p') {
            notice = snapshots.snap(g, views.get(current).snapshot());
        } else if (key == 'o') {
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
