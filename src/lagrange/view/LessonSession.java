package lagrange.view;

import java.io.File;
import java.util.List;
import java.util.function.Consumer;
import lagrange.files.DataFiles;
import lagrange.files.JsonObject;
import lagrange.lesson.Lesson;
import lagrange.mode.Mode;
import lagrange.window.Arguments;

/**
 * The lesson as every shell runs it: 'l' starts it (the lecture's, data/lesson/ file by file, or
 * a folder of one's own) or leaves it; n / b and PAGE DOWN / UP step it, ENTER shows the page's
 * answer; a page's message only when it says more than the page's own line. What a page shows
 * goes to the session through {@code show}, as what opening a file did.
 */
final class LessonSession {

    private final Presenter presenter;
    private final Opener opener;
    private final File data;
    private final Consumer<Opener.Opened> show;

    LessonSession(Fonts fonts, Opener opener, File data, Consumer<Opener.Opened> show) {
        this.presenter = new Presenter(fonts);
        this.opener = opener;
        this.data = data;
        this.show = show;
    }

    boolean isOn() {
        return presenter.isOn();
    }

    /** Starts the lesson in {@code folder}: the lecture's ({@link Arguments#LECTURE_LESSON}) or another folder. */
    void start(String folder) {
        List<File> pages = folder.equals(Arguments.LECTURE_LESSON)
                ? DataFiles.jsonFiles(data, Arguments.LECTURE_LESSON) : Lesson.pagesIn(new File(folder));
        showPage(presenter.start(pages, folder, opener));
    }

    /** 'l': the lesson in {@code folder} from its first page, or none. */
    void toggle(String folder) {
        if (presenter.isOn()) {
            presenter.leave();
        } else {
            start(folder);
        }
    }

    /** The lesson's keys while it is on: true when the key was one of them ({@code mode} is let go before a step). */
    boolean key(Key typed, Mode mode) {
        if (!presenter.isOn()) {
            return false;
        }
        int direction = Presenter.direction(typed.key(), typed.keyCode());
        if (direction != 0) {
            mode.release();
            showPage(presenter.step(direction, opener));
            return true;
        }
        if (typed.key() == Key.ENTER || typed.key() == Key.RETURN) {
            presenter.toggleReveal();
            return true;
        }
        return false;
    }

    /** The column's panels: the page's caption while the lesson is on. */
    List<Panel> panels(Mode mode) {
        return presenter.isOn() ? List.of(presenter.panel(mode)) : List.of();
    }

    /** The header's line: "page 3 of 20" and the lesson's keys, "" when off. */
    String line() {
        return presenter.isOn() ? presenter.line() : "";
    }

    /** Adds the page (and its title) to a snapshot, so that snapping every page gives a printable set. */
    void mark(JsonObject snapshot) {
        if (presenter.isOn()) {
            snapshot.put("lesson", presenter.json());
            if (!presenter.title().isEmpty()) {
                snapshot.put("title", presenter.title());
            }
        }
    }

    private void showPage(Opener.Opened opened) {
        show.accept(opened.message().startsWith("opened ") ? new Opener.Opened(opened.view(), "") : opened);
    }
}
