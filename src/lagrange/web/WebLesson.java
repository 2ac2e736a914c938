package lagrange.web;

import java.io.File;
import java.util.List;
import java.util.function.Consumer;
import lagrange.files.DataFiles;
import lagrange.files.JsonObject;
import lagrange.mode.Mode;
import lagrange.view.Fonts;
import lagrange.view.Opener;
import lagrange.view.Panel;
import lagrange.view.Presenter;
import lagrange.window.Arguments;

/**
 * The lecture's lesson in the page, as the desktop's shell runs it: 'l' starts it (data/lesson/,
 * page by page) or leaves it, n / b and PAGE DOWN / UP step it, ENTER shows the page's answer; a
 * page's message only when it says more than the page's own line. What a page shows goes to
 * the sketch through {@code show}, as what opening a file did.
 */
final class WebLesson {

    private final Presenter presenter;
    private final Opener opener;
    private final File data;
    private final Consumer<Opener.Opened> show;

    WebLesson(Fonts fonts, Opener opener, File data, Consumer<Opener.Opened> show) {
        this.presenter = new Presenter(fonts);
        this.opener = opener;
        this.data = data;
        this.show = show;
    }

    boolean isOn() {
        return presenter.isOn();
    }

    /** 'l': the lesson from its first page, or none. */
    void toggle() {
        if (presenter.isOn()) {
            presenter.leave();
        } else {
            List<File> pages = DataFiles.jsonFiles(data, Arguments.LECTURE_LESSON);
            showPage(presenter.start(pages, Arguments.LECTURE_LESSON, opener));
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
        if (typed.key() == Key.ENTER) {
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
