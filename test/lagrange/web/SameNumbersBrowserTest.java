package lagrange.web;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.stream.Stream;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/**
 * For every shipped example and every page of the lesson, the page says what the desktop's
 * views say on the JVM ({@link JvmSketch}), to the character: the status line, the message
 * (what opening did), and the snapshot's JSON, every number of it (Neville blends with + - * /
 * only, IEEE-754 on both; TeaVM's Double.toString writes them as the JVM does).
 */
class SameNumbersBrowserTest {

    private static WebPage page;

    @BeforeAll
    static void start() throws IOException {
        UnportableFormats.assumeNone();
        page = WebPage.start(1280, 800, 1);
        page.open("");
        page.fitViewport(1280, 720);
    }

    @AfterAll
    static void stop() throws IOException {
        if (page != null) {
            page.close();
        }
    }

    @Test
    void everyExampleOpensToTheDesktopsStatusMessageAndJson() throws IOException {
        long examples;
        try (Stream<Path> files = Files.list(Path.of("data/examples"))) {
            examples = files.filter(f -> f.toString().endsWith(".json")).count();
        }
        assertTrue(examples >= 9, examples + " examples");
        try (JvmSketch desktop = new JvmSketch()) {
            for (int i = 0; i < examples; i++) {
                page.type(String.valueOf(WebSketch.NEXT_EXAMPLE));
                desktop.type(String.valueOf(WebSketch.NEXT_EXAMPLE));
                assertSame(desktop, "example " + (i + 1));
            }
        }
    }

    @Test
    void everyLessonPageShowsTheDesktopsStatusMessageAndJson() throws IOException {
        try (JvmSketch desktop = new JvmSketch()) {
            page.type("l");
            desktop.type("l");
            assertTrue(page.status().length() > 0, "a status");
            for (int pageNumber = 1; pageNumber <= 20; pageNumber++) {
                assertSame(desktop, "lesson page " + pageNumber);
                page.type("n");
                desktop.type("n");
            }
            page.type("l"); // leave it, for the other test
            desktop.type("l");
        }
    }

    private static void assertSame(JvmSketch desktop, String what) {
        assertEquals(desktop.spokenStatus(), page.status(), what + ": the status line");
        assertEquals(desktop.sketch.session().messages(0).replace('\n', ' '), page.message(), what + ": the message");
        page.script("window.lagrange.link = '';");
        page.type(String.valueOf(TouchKeys.LINK));
        page.waitUntil("the link", () -> !((String) page.script("return window.lagrange.link;")).isEmpty());
        String link = (String) page.script("return window.lagrange.link;");
        assertEquals(desktop.compactJson(), JvmSketch.linked(link), what + ": the snapshot's JSON");
    }
}
