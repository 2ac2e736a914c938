package lagrange.sketch;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.File;
import java.util.List;
import lagrange.files.ReadProblem;
import lagrange.lesson.Lesson;
import lagrange.lesson.PageNotes;
import lagrange.plot.FunctionPlot;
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
            PageNotes notes = PageNotes.read(JsonTree.read(page));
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
}
