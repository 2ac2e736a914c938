package lagrange.view;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.File;
import java.util.List;
import lagrange.lesson.Lesson;
import lagrange.lesson.LessonText;
import org.junit.jupiter.api.Test;

/**
 * Answers wait for ENTER (issue 27, item 6): on practice 3 and 4 the pyramid's row of weights
 * would show the answer, (-1/6, 2/3, 2/3, -1/6) and (-1/16, 9/16, 9/16, -1/16), before ENTER;
 * "ENTER: answer" is named only on pages that have one, and ENTER elsewhere says there is none.
 */
class LessonAnswersWaitTest {

    private final OpenerTest fresh = new OpenerTest();
    private final Opener opener = new Opener(new File("target/none"), new File("target/none"), fresh.views);
    private final Presenter presenter = new Presenter(Offscreen.FONTS);

    /** The frame of the page on now, in the window a classroom's projector gives (and the default one). */
    private List<String> drawnTexts(int view, int width, int height) {
        View shown = fresh.views.get(view);
        return DrawnScene.of(new Frame.Content(shown, view, fresh.views.size(), "",
                List.of(presenter.panel(shown.mode())), presenter.line()), width, height).texts.stream()
                .map(DrawnScene.Text::text).toList();
    }

    @Test
    void thePyramidKeepsItsWeightsBackUntilEnterOnPracticeThreeAndFour() {
        int checked = 0;
        for (Opener.Opened opened = presenter.start(Lesson.pagesIn(LessonText.LESSON), "lesson", opener);
                opened.view() >= 0; opened = presenter.step(1, opener)) {
            String firstWeight = presenter.title().startsWith("Practice problem 3") ? "w0 -1/6"
                    : presenter.title().startsWith("Practice problem 4") ? "w0 -1/16" : null;
            if (firstWeight == null) {
                continue;
            }
            List<String> small = drawnTexts(opened.view(), 600, 600);
            assertFalse(small.contains(firstWeight), presenter.title() + " before ENTER, 600 x 600: " + small);
            // beside the drawing the pyramid has room: its row of weights says how to see them, then shows them
            List<String> before = drawnTexts(opened.view(), 1920, 1080);
            assertFalse(before.contains(firstWeight), presenter.title() + " before ENTER: " + before);
            assertTrue(before.stream().anyMatch(t -> t.contains("ENTER shows them")), "the row says how to see them: " + before);
            presenter.toggleReveal();
            List<String> after = drawnTexts(opened.view(), 1920, 1080);
            assertTrue(after.contains(firstWeight), presenter.title() + " after ENTER: " + after);
            checked++;
        }
        assertEquals(2, checked, "practice 3 and 4");
    }

    @Test
    void enterIsNamedOnlyWhereThereIsAnAnswerAndElsewhereSaysThereIsNone() {
        int answered = 0;
        int unanswered = 0;
        for (Opener.Opened opened = presenter.start(Lesson.pagesIn(LessonText.LESSON), "lesson", opener);
                opened.view() >= 0; opened = presenter.step(1, opener)) {
            boolean hasAnswer = drawnTexts(opened.view(), 600, 600).stream().anyMatch(t -> t.contains("ENTER shows the answer"));
            assertEquals(hasAnswer, presenter.line().contains("ENTER: answer"), presenter.line());
            presenter.toggleReveal();
            List<String> revealed = drawnTexts(opened.view(), 600, 600);
            String all = String.join(" ", revealed);
            assertEquals(!hasAnswer, all.contains("This page has no answer to reveal"), presenter.title() + ": " + revealed);
            if (hasAnswer) {
                answered++;
            } else {
                unanswered++;
            }
        }
        assertEquals(5, answered, "the five practice problems");
        assertEquals(16, unanswered, "the slides");
    }
}
