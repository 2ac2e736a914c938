package lagrange.lesson;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.File;
import java.util.List;
import java.util.regex.Pattern;
import lagrange.Neville;
import lagrange.files.ReadProblem;
import lagrange.samples.FunctionSamples;
import lagrange.view.Opener;
import lagrange.view.OpenerTest;
import org.junit.jupiter.api.Test;

/**
 * The shipped lesson answers its own questions and follows the lecture (issue 27, items 7 and
 * 10): the motivation comes first, practice 2 says where the particle is, practice 5 gives the
 * construction, and no caption chains keys into a formula.
 */
class LessonAnswersTest {

    /** The lecture's slides in order, as the pages' titles begin: the motivation before the problem statement. */
    private static final List<String> LECTURE_ORDER = List.of("Motivation", "The problem", "The linear case",
            "The key idea", "Goldman", "Neville's algorithm for n = 4", "Example for n = 5", "Uniqueness",
            "Recursive", "Iterative", "From functions to curves", "Blending other attributes",
            "Lack of local control", "Other schemes", "Practice problem 1", "Practice problem 2",
            "Practice problem 3", "Practice problem 4", "Practice problem 5", "Project 1, Part A", "Project 1, Part B");

    @Test
    void thePagesFollowTheLecturesSlidesBeginningWithItsMotivation() throws ReadProblem {
        List<PageNotes> pages = LessonText.all();
        assertEquals(LECTURE_ORDER.size(), pages.size(), "21 pages");
        for (int page = 0; page < pages.size(); page++) {
            assertTrue(pages.get(page).title().startsWith(LECTURE_ORDER.get(page)),
                    "page " + (page + 1) + ": " + pages.get(page).title());
        }
    }

    @Test
    void theMotivationPageShowsRungesSwingInTheSamplesMode() {
        File first = Lesson.pagesIn(LessonText.LESSON).get(0);
        OpenerTest fresh = new OpenerTest();
        Opener.Opened opened = new Opener(new File("target/none"), new File("target/none"), fresh.views).open(first);
        assertEquals(3, opened.view(), "the function samples mode: " + opened.message());
        FunctionSamples samples = (FunctionSamples) fresh.views.get(3).mode();
        assertTrue(samples.status().startsWith("Runge, 11 equispaced nodes"), samples.status());
        assertTrue(samples.polynomial().maxError() > 1, "the swing shows: the polynomial is off by more than f's range: "
                + samples.polynomial().maxError());
    }

    @Test
    void practiceTwoRevealsWhereTheParticleIsAtHalfASecondAsNevilleComputesIt() throws ReadProblem {
        PageNotes notes = LessonText.notes(page("Practice problem 2"));
        assertTrue(notes.caption().contains("t = 0.5"), notes.caption());
        // the page's keyframes A (100, 420), B (300, 150), C (500, 420) at 0, 1, 2 s
        double[] times = {0, 1, 2};
        double x = Neville.iterative(times, new double[] {100, 300, 500}, 0.5);
        double y = Neville.iterative(times, new double[] {420, 150, 420}, 0.5);
        assertEquals(200, x, 0, "3/8 100 + 3/4 300 - 1/8 500");
        assertEquals(217.5, y, 0, "3/8 420 + 3/4 150 - 1/8 420");
        assertTrue(notes.reveal().contains("weights (3, 6, -1)/8 on A, B, C: P(0.5) = (200, 217.5)"), notes.reveal());
        assertFalse(notes.reveal().contains("{"), "every mark is put in: " + notes.reveal());
    }

    @Test
    void theReadmeQuotesPracticeTwosAnswerAsTheRevealComputesIt() throws Exception {
        String readme = java.nio.file.Files.readString(java.nio.file.Path.of("README.md")).replaceAll("\\s*\\n\\s*", " ");
        java.util.regex.Matcher quoted = Pattern.compile("practice 2's particle at t = 0.5, (\\([^)]*\\)), with its weights"
                + " (\\([^)]*\\)/[0-9]+)").matcher(readme);
        assertTrue(quoted.find(), "README.md no longer quotes practice 2's answer");
        String reveal = LessonText.notes(page("Practice problem 2")).reveal();
        assertTrue(reveal.contains("weights " + quoted.group(2) + " on A, B, C: P(0.5) = " + quoted.group(1)), reveal);
    }

    @Test
    void practiceFiveRevealsTheConstructionOnThePagesOwnNodes() throws ReadProblem {
        PageNotes notes = LessonText.notes(page("Practice problem 5"));
        String reveal = notes.reveal();
        assertTrue(reveal.startsWith("P(t, a, A, B, C, e, D, E, F, d)"), "it answers the procedure asked: " + reveal);
        assertTrue(reveal.contains("T = {a - d, a, a + d, e - d, e, e + d}, V = {A, B, C, D, E, F}"), reveal);
        assertTrue(reveal.contains("Q[i] = ((t - T[i-j]) Q[i] - (t - T[i]) Q[i-1]) / (T[i] - T[i-j])"),
                "the lecture's one-array update, on the six: " + reveal);
        assertTrue(reveal.contains("return Q[5]"), reveal);
        assertFalse(reveal.contains("apex of the pyramid over"), "not the question said again: " + reveal);
    }

    /** "1 + c a": keys glued by a plus, read as a formula by a class; keys are named in words. */
    private static final Pattern CHAINED_KEYS = Pattern.compile("(^|\\s)\\S \\+ \\S \\S([\\s.,;]|$)");

    @Test
    void everyCaptionNamesItsKeysInWordsNotChainedByPlus() throws ReadProblem {
        for (PageNotes notes : LessonText.all()) {
            assertFalse(CHAINED_KEYS.matcher(notes.caption()).find(), notes.title() + ": " + notes.caption());
        }
        String blending = LessonText.notes(page("Blending other attributes")).caption();
        assertTrue(blending.contains("Press 1 to select keyframe 1, then c to change its colour and a to turn it"),
                blending);
    }

    private static File page(String titleStart) throws ReadProblem {
        for (File page : Lesson.pagesIn(LessonText.LESSON)) {
            if (LessonText.notes(page).title().startsWith(titleStart)) {
                return page;
            }
        }
        throw new AssertionError("no page titled " + titleStart);
    }
}
