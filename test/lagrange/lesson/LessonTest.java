package lagrange.lesson;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.File;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import lagrange.files.ReadProblem;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class LessonTest {

    @TempDir
    Path folder;

    @Test
    void pagesGoInFileNameOrderAndOnlyJsonFilesCount() throws IOException {
        for (String name : new String[] {"10-b.json", "02-a.json", "notes.txt", "01-c.json"}) {
            Files.writeString(folder.resolve(name), "{}");
        }
        Files.createDirectory(folder.resolve("03-folder.json"));
        assertEquals(List.of("01-c.json", "02-a.json", "10-b.json"),
                Lesson.pagesIn(folder.toFile()).stream().map(File::getName).toList());
        assertEquals(List.of(), Lesson.pagesIn(folder.resolve("none").toFile()));
    }

    @Test
    void stepsStopAtTheEndsAndHideTheAnswer() {
        Lesson lesson = new Lesson(List.of(new File("a.json"), new File("b.json"), new File("c.json")));
        assertEquals(1, lesson.page());
        assertEquals(3, lesson.pages());
        assertFalse(lesson.step(-1), "before the first");
        assertFalse(lesson.step(0));
        lesson.toggleReveal();
        assertTrue(lesson.revealed());
        assertTrue(lesson.step(5), "one page, however far asked");
        assertEquals(2, lesson.page());
        assertEquals("b.json", lesson.file().getName());
        assertFalse(lesson.revealed(), "a new page's answer is hidden");
        assertTrue(lesson.step(1));
        assertFalse(lesson.step(1), "past the last");
        assertEquals(3, lesson.page());
        lesson.toggleReveal();
        lesson.toggleReveal();
        assertFalse(lesson.revealed());
        assertTrue(lesson.step(-1));
        assertEquals(2, lesson.page());
        assertThrows(IllegalArgumentException.class, () -> new Lesson(List.of()));
    }

    @Test
    void notesReadTitleCaptionAndRevealAndNameWhatIsWrong() throws ReadProblem {
        assertEquals(new PageNotes("The key idea", "drag point 1", ""),
                PageNotes.read(Map.of("title", "The key idea", "caption", "drag point 1")));
        assertEquals(new PageNotes("", "try", "the answer"), PageNotes.read(Map.of("caption", "try", "reveal", "the answer")));
        assertEquals("caption", assertThrows(ReadProblem.class, () -> PageNotes.read(Map.of("title", "t"))).field());
        assertEquals("reveal", assertThrows(ReadProblem.class,
                () -> PageNotes.read(Map.of("caption", "c", "reveal", List.of()))).field());
        assertEquals("caption", assertThrows(ReadProblem.class, () -> PageNotes.read(Map.of("caption", 3.0))).field());
        assertEquals("title", assertThrows(ReadProblem.class,
                () -> PageNotes.read(Map.of("caption", "c", "title", true))).field());
        assertEquals("", assertThrows(ReadProblem.class, () -> PageNotes.read(List.of())).field());
    }
}
