package lagrange.view;

import java.io.File;
import java.util.List;
import java.util.function.BiConsumer;
import java.util.function.Consumer;
import lagrange.lesson.Lesson;
import lagrange.lesson.LessonText;

/**
 * The lecture's lesson walked page by page, and every shipped example opened, as the window
 * shows them: each page's frame handed over while it is on (the views are the same objects from
 * page to page, so a frame is drawn before the next page opens), offscreen.
 */
final class ShownPages {

    private final OpenerTest fresh = new OpenerTest();
    private final Opener opener = new Opener(new File("target/none"), new File("target/none"), fresh.views);
    final Presenter presenter = new Presenter(Offscreen.FONTS);
    private int view;

    /** Calls {@code page} on every lesson page in turn, opened as written (its answer not yet shown); returns how many. */
    int eachLessonPage(Consumer<ShownPages> page) {
        int pages = 0;
        for (Opener.Opened opened = presenter.start(Lesson.pagesIn(LessonText.LESSON), "lesson", opener);
                opened.view() >= 0; opened = presenter.step(1, opener)) {
            view = opened.view();
            page.accept(this);
            pages++;
        }
        return pages;
    }

    /** The frame of the page on now, with its caption in the column and the lesson's line. */
    Frame.Content content() {
        View shown = fresh.views.get(view);
        return new Frame.Content(shown, view, fresh.views.size(), "", List.of(presenter.panel(shown.mode())), presenter.line());
    }

    /** Calls {@code example} with each shipped example's name and frame, just opened; returns how many. */
    static int eachExample(BiConsumer<String, Frame.Content> example) {
        File[] examples = new File("data/examples").listFiles((d, n) -> n.endsWith(".json"));
        for (File file : examples) {
            OpenerTest opened = new OpenerTest();
            int view = new Opener(new File("target/none"), new File("target/none"), opened.views).open(file).view();
            example.accept(file.getName(), new Frame.Content(opened.views.get(view), view, opened.views.size(), "", List.of()));
        }
        return examples.length;
    }
}
