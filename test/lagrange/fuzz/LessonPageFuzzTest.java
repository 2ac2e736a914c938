package lagrange.fuzz;

import static org.junit.jupiter.api.Assertions.assertEquals;

import com.code_intelligence.jazzer.junit.FuzzTest;
import java.io.File;
import java.io.IOException;
import java.nio.file.Files;
import java.util.LinkedHashMap;
import java.util.Map;
import lagrange.files.Json;
import lagrange.files.ReadProblem;
import lagrange.lesson.PageNotes;
import org.junit.jupiter.api.extension.ExtendWith;

/**
 * A lesson's page, any bytes, read as the lesson reads it: the drawing opened as any file
 * ({@link SnapshotFuzzTest#opens}), and its notes (title, caption, reveal) read from the same
 * tree, refused where they are wrong or written back to a page whose notes read the same.
 */
@ExtendWith(QuietReplay.class)
class LessonPageFuzzTest {

    /** One scratch page a test JVM, into which each input is written in turn. */
    private static File scratch;

    @FuzzTest
    void lessonPage(byte[] page) throws Exception {
        File written = scratch(page);
        Object tree;
        try {
            tree = Budget.within("reading the page", () -> Json.read(written));
        } catch (ReadProblem notJson) {
            Refusals.namesWhere(notJson, null);
            return;
        }
        SnapshotFuzzTest.opens(tree);
        PageNotes notes;
        try {
            notes = Budget.within("the page's notes", () -> PageNotes.read(tree));
        } catch (ReadProblem wrong) {
            Refusals.namesWhere(wrong, tree);
            return;
        }
        Map<String, Object> rewritten = new LinkedHashMap<>();
        rewritten.put("title", notes.title());
        rewritten.put("caption", notes.caption());
        rewritten.put("reveal", notes.reveal());
        assertEquals(notes, PageNotes.read(Json.parse(Json.write(rewritten))), "the notes written back");
    }

    private static synchronized File scratch(byte[] bytes) throws IOException {
        if (scratch == null) {
            scratch = File.createTempFile("fuzz-lesson-page", ".json");
            scratch.deleteOnExit();
        }
        Files.write(scratch.toPath(), bytes);
        return scratch;
    }
}
