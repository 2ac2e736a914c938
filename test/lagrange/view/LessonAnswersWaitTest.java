package lagrange.view;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

/**
 * Answers wait for ENTER (issue 27, item 6): on practice 3 and 4 the pyramid's row of weights
 * would show the answer, (-1/6, 2/3, 2/3, -1/6) and (-1/16, 9/16, 9/16, -1/16), before ENTER;
 * "ENTER: answer" is named only on pages that have one, and ENTER elsewhere says there is none.
 */
class LessonAnswersWaitTest {

    /** The texts of the page on now, drawn in the window a classroom's projector gives (and the default one). */
    private static List<String> drawnTexts(ShownPages page, int width, int height) {
        return DrawnScene.of(page.content(), width, height).texts.stream().map(DrawnScene.Text::text).toList();
    }

    @Test
    void thePyramidKeepsItsWeightsBackUntilEnterOnPracticeThreeAndFour() {
        List<String> checked = new ArrayList<>();
        new ShownPages().eachLessonPage(page -> {
            String title = page.presenter.title();
            String firstWeight = title.startsWith("Practice problem 3") ? "w0 -1/6"
                    : title.startsWith("Practice problem 4") ? "w0 -1/16" : null;
            if (firstWeight == null) {
                return;
            }
            List<String> small = drawnTexts(page, 600, 600);
            assertFalse(small.contains(firstWeight), title + " before ENTER, 600 x 600: " + small);
            // beside the drawing the pyramid has room: its row of weights says how to see them, then shows them
            List<String> before = drawnTexts(page, 1920, 1080);
            assertFalse(before.contains(firstWeight), title + " before ENTER: " + before);
            assertTrue(before.stream().anyMatch(t -> t.contains("ENTER shows them")), "the row says how to see them: " + before);
            page.presenter.toggleReveal();
            List<String> after = drawnTexts(page, 1920, 1080);
            assertTrue(after.contains(firstWeight), title + " after ENTER: " + after);
            checked.add(title);
        });
        assertEquals(2, checked.size(), "practice 3 and 4: " + checked);
    }

    @Test
    void enterIsNamedOnlyWhereThereIsAnAnswerAndElsewhereSaysThereIsNone() {
        List<String> answered = new ArrayList<>();
        List<String> unanswered = new ArrayList<>();
        new ShownPages().eachLessonPage(page -> {
            boolean hasAnswer = drawnTexts(page, 600, 600).stream().anyMatch(t -> t.contains("ENTER shows the answer"));
            assertEquals(hasAnswer, page.presenter.line().contains("ENTER: answer"), page.presenter.line());
            page.presenter.toggleReveal();
            List<String> revealed = drawnTexts(page, 600, 600);
            String all = String.join(" ", revealed);
            assertEquals(!hasAnswer, all.contains("This page has no answer to reveal"), page.presenter.title() + ": " + revealed);
            (hasAnswer ? answered : unanswered).add(page.presenter.title());
        });
        assertEquals(5, answered.size(), "the five practice problems: " + answered);
        assertEquals(16, unanswered.size(), "the slides");
    }
}
