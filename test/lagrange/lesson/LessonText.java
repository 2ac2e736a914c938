package lagrange.lesson;

import java.io.File;
import java.util.List;
import lagrange.files.Json;
import lagrange.files.ReadProblem;

/** The shipped lesson's pages and their notes as the window reads them, for tests in any package. */
public final class LessonText {

    public static final File LESSON = new File("data", "lesson");

    private LessonText() {
    }

    /** The page's title, caption and reveal, read as the presenter reads them (marks in the reveal put in). */
    public static PageNotes notes(File page) throws ReadProblem {
        return PageNotes.read(Json.read(page));
    }

    /** Every shipped page's notes, in the lesson's order. */
    public static List<PageNotes> all() throws ReadProblem {
        List<PageNotes> notes = new java.util.ArrayList<>();
        for (File page : Lesson.pagesIn(LESSON)) {
            notes.add(notes(page));
        }
        return notes;
    }
}
