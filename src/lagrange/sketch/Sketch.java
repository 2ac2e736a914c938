package lagrange.sketch;

import java.io.File;
import java.util.List;
import lagrange.files.DataFiles;
import lagrange.page.ProjectPage;
import lagrange.view.Key;
import lagrange.view.Session;
import lagrange.window.Arguments;
import lagrange.window.Layout;
import processing.core.PApplet;

/**
 * The window: it hands each event to the {@link Session} (the sketch on every surface: its modes,
 * lesson and messages) in the window's pixels, and each frame has it draw on the window's
 * graphics through the one {@link ProcessingCanvas}. What only a desktop does is here: 'p' saves
 * the frame the session hands back as a picture beside its JSON and SVG ({@link Snapshots}), 'w'
 * (or 'W') writes the project page, pictures/index.html, as {@code --page} does with no window,
 * and 'o' (or 'O') opens the next example, then the snapshots, in turn.
 */
public class Sketch extends PApplet {

    /** The stage's side: the models', the files' and the tests' units. */
    public static final int SIZE = Layout.STAGE;

    private Session session;
    private Snapshots snapshots;
    private Arguments arguments;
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
        File data = DataFiles.folder(sketchFile(""));
        session = new Session(data, sketchFile("pictures"), arguments.lesson().orElse(Arguments.LECTURE_LESSON), "wWoO");
        surface.setTitle(session.title());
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
        snapshots = new Snapshots(sketchFile("pictures"));
        // the one argument after the class name: a snapshot's or an example's JSON to open
        arguments.file().ifPresent(file -> session.open(new File(file)));
        arguments.lesson().ifPresent(session::startLesson);
    }

    @Override
    public void draw() {
        if (canvas == null || !canvas.draws(g)) {
            canvas = new ProcessingCanvas(g);
        }
        int now = millis();
        Session.Shot shot = session.draw(canvas, now);
        if (shot != null) {
            session.notice(snapshots.snap(g, shot.data(), shot.layout(), pixelDensity, shot.svg()), now);
        }
    }

    @Override
    public void mousePressed() {
        session.press(mouseX, mouseY);
    }

    @Override
    public void mouseMoved() {
        session.move(mouseX, mouseY);
    }

    @Override
    public void mouseDragged() {
        session.drag(mouseX, mouseY);
    }

    @Override
    public void mouseReleased() {
        session.release();
    }

    @Override
    public void keyPressed() {
        if (!session.key(new Key(key, keyCode))) {
            if (key == 'w' || key == 'W') {
                session.notice(ProjectPage.write(sketchFile(""), System.out).message(), millis()); // and on the console
            } else { // 'o'
                session.openNext();
            }
        }
    }
}
