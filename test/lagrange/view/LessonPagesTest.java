package lagrange.view;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.File;
import java.util.List;
import lagrange.files.Json;
import lagrange.files.ReadProblem;
import lagrange.lesson.Lesson;
import lagrange.lesson.PageNotes;
import lagrange.plot.FunctionPlot;
import lagrange.sketch.Console;
import lagrange.window.Layout;
import org.junit.jupiter.api.Test;

/** The lecture's lesson as shipped: every page opens with no refusal and has a caption; the practice answers are computed. */
class LessonPagesTest {

    private static final File LESSON = new File("data", "lesson");

    @Test
    void everyShippedPageOpensWithNoRefusalAndSaysWhatToSee() throws ReadProblem {
        List<File> pages = Lesson.pagesIn(LESSON);
        assertTrue(pages.size() >= 20, "the lecture's pages: " + pages.size());
        for (File page : pages) {
            OpenerTest fresh = new OpenerTest();
            Opener.Opened opened = new Opener(new File("target/none"), new File("target/none"), fresh.views).open(page);
            assertTrue(opened.view() >= 0, opened.message());
            assertFalse(fresh.views.get(opened.view()).mode().message().contains(" moved "), page + " opened as written");
            PageNotes notes = PageNotes.read(Json.read(page));
            assertFalse(notes.title().isEmpty(), page + " has a title");
            assertTrue(notes.caption().length() > 40, page + " says what to see and try");
        }
    }

    @Test
    void thePracticeProblemsRevealTheirWeightsComputedOverACommonDenominator() {
        Presenter presenter = new Presenter(Offscreen.FONTS);
        OpenerTest fresh = new OpenerTest();
        Opener opener = new Opener(new File("target/none"), new File("target/none"), fresh.views);
        presenter.start(Lesson.pagesIn(LESSON), "lesson", opener);
        String three = "";
        String four = "";
        for (int page = 1; page < 30; page++) {
            String title = presenter.title();
            FunctionPlot plot = (FunctionPlot) fresh.views.get(0).mode();
            if (title.startsWith("Practice problem 3")) {
                three = Presenter.answer(PageNotes.WEIGHTS, plot);
            } else if (title.startsWith("Practice problem 4")) {
                four = Presenter.answer(PageNotes.WEIGHTS, plot);
            }
            presenter.step(1, opener);
        }
        assertEquals("(-1, 4, 4, -1)/6 at t* = 300", three, "-1/6, 2/3, 2/3, -1/6");
        assertEquals("(-1, 9, 9, -1)/16 at t* = 300", four);
    }

    @org.junit.jupiter.api.io.TempDir
    java.nio.file.Path folder;

    /** A broken page is named, and the lesson goes on with the next; a page with no caption is named too. */
    @Test
    void aPageThatCannotBeReadIsNamedAndTheLessonGoesOn() throws Exception {
        java.nio.file.Files.copy(new File(LESSON, "01-the-problem.json").toPath(), folder.resolve("1-good.json"));
        java.nio.file.Files.writeString(folder.resolve("2-broken.json"), "{\"format\": 1, \"mode\": ");
        java.nio.file.Files.copy(new File("data/examples/1-part-a-five-points.json").toPath(), folder.resolve("3-no-caption.json"));
        java.nio.file.Files.copy(new File(LESSON, "03-the-key-idea-for-n-3.json").toPath(), folder.resolve("4-good.json"));
        OpenerTest fresh = new OpenerTest();
        Opener opener = new Opener(new File("target/none"), new File("target/none"), fresh.views);
        Presenter presenter = new Presenter(Offscreen.FONTS);
        String printed = Console.capture(() -> {
            assertEquals(0, presenter.start(Lesson.pagesIn(folder.toFile()), folder.toString(), opener).view());
            Opener.Opened broken = presenter.step(1, opener);
            assertEquals(-1, broken.view());
            assertTrue(broken.message().contains("2-broken.json"), broken.message());
            assertTrue(presenter.line().startsWith("page 2 of 4"), presenter.line());
            Opener.Opened uncaptioned = presenter.step(1, opener);
            assertTrue(uncaptioned.message().contains("3-no-caption.json") && uncaptioned.message().contains("caption"),
                    uncaptioned.message());
            Opener.Opened good = presenter.step(1, opener);
            assertEquals(0, good.view(), "the lesson goes on");
            assertEquals("", good.message());
            assertEquals("page 4 of 4    " + Presenter.KEYS_WITHOUT_ANSWER, presenter.line(), "a page with no answer names no ENTER");
            assertEquals("The key idea for n = 3", presenter.title());
            assertEquals(-1, presenter.step(1, opener).view(), "past the last page: nothing opens");
            return null;
        }).printed();
        assertTrue(printed.contains("2-broken.json"), "the console names the broken page too: " + printed);
    }

    @Test
    void everyPagesHeaderLineShowsWholeBesideThePicture() {
        Presenter presenter = new Presenter(Offscreen.FONTS);
        OpenerTest fresh = new OpenerTest();
        Opener opener = new Opener(new File("target/none"), new File("target/none"), fresh.views);
        processing.core.PGraphics g = Offscreen.canvas();
        g.beginDraw();
        Offscreen.on(g).textFont(Offscreen.FONTS.text);
        float room = Header.pictureLeft(Layout.STAGE) - 2 * Header.MARGIN;
        int pages = 0;
        for (Opener.Opened opened = presenter.start(Lesson.pagesIn(LESSON), "lesson", opener); opened.view() >= 0;
                opened = presenter.step(1, opener)) {
            assertTrue(g.textWidth(presenter.line()) <= room, g.textWidth(presenter.line()) + ": " + presenter.line());
            assertTrue(presenter.line().endsWith(Presenter.KEYS) || presenter.line().endsWith(Presenter.KEYS_WITHOUT_ANSWER),
                    presenter.line());
            pages++;
        }
        g.endDraw();
        assertTrue(pages >= 20, "the whole lesson: " + pages);
    }

    @Test
    void pageDownAndNGoOnPageUpAndBGoBackAndNoOtherKeyDoes() {
        assertEquals(1, Presenter.direction((char) processing.core.PConstants.CODED, java.awt.event.KeyEvent.VK_PAGE_DOWN));
        assertEquals(-1, Presenter.direction((char) processing.core.PConstants.CODED, java.awt.event.KeyEvent.VK_PAGE_UP));
        assertEquals(0, Presenter.direction((char) processing.core.PConstants.CODED, java.awt.event.KeyEvent.VK_UP));
        assertEquals(1, Presenter.direction('n', 0));
        assertEquals(1, Presenter.direction('N', 0));
        assertEquals(-1, Presenter.direction('b', 0));
        assertEquals(-1, Presenter.direction('B', 0));
        assertEquals(0, Presenter.direction('p', 0));
    }
}
