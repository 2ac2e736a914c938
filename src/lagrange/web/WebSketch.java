package lagrange.web;

import java.io.File;
import lagrange.draw.Canvas;
import lagrange.files.DataFiles;
import lagrange.view.Key;
import lagrange.view.Session;
import lagrange.window.Arguments;

/**
 * The sketch as the page runs it: the desktop's {@link Session}, reading data/ and writing
 * pictures/ through java.io.File (in the page, TeaVM's in-memory file system, which
 * {@link Bundle} fills), with the page's own answers to the keys a shell does itself: 'p'
 * downloads, 'o' picks a file, 'x' opens the next example (what 'o' does on a desktop), 'k'
 * copies the state's link, and 'w' says that the project page is written on a desktop.
 */
public final class WebSketch {

    /** What the page must do after a key, beyond what the sketch did. */
    public enum Request { NONE, PICK_FILE, COPY_LINK }

    /** The page's own key for the next example, which the desktop's 'o' opens. */
    public static final char NEXT_EXAMPLE = 'x';

    private final Session session;
    private final WebSnapshots snapshots;

    /** The sketch of the folder {@code working}, whose data/ it reads and whose pictures/ it numbers snapshots in. */
    public WebSketch(File working) {
        File pictures = new File(working, "pictures");
        session = new Session(new File(working, DataFiles.FOLDER), pictures, Arguments.LECTURE_LESSON,
                "wWoO" + NEXT_EXAMPLE + TouchKeys.LINK);
        snapshots = new WebSnapshots(pictures);
    }

    /** The sketch itself: its state, its messages, its pointer. */
    public Session session() {
        return session;
    }

    /**
     * Draws one frame on {@code canvas}, {@code millis} after the page started; when a snapshot
     * was asked for, returns it to download (its JSON says where the stage lies at {@code ratio}
     * device pixels a pixel), else null.
     */
    public WebSnapshots.Snap draw(Canvas canvas, long millis, double ratio) {
        Session.Shot shot = session.draw(canvas, millis);
        if (shot == null) {
            return null;
        }
        WebSnapshots.Snap snap = snapshots.snap(shot.data(), shot.layout(), ratio, shot.svg());
        session.notice(snap.message(), millis);
        return snap;
    }

    /** A key, as the desktop's keyPressed takes it; what the page must then do. */
    public Request key(Key typed, long millis) {
        if (session.key(typed)) {
            return Request.NONE;
        }
        return switch (typed.key()) {
            case 'o', 'O' -> Request.PICK_FILE;
            case TouchKeys.LINK -> Request.COPY_LINK;
            case NEXT_EXAMPLE -> {
                session.openNext();
                yield Request.NONE;
            }
            default -> { // 'w'
                session.notice("the project page is written by the sketch on a desktop (w or --page);"
                        + " here p downloads each snapshot", millis);
                yield Request.NONE;
            }
        };
    }
}
