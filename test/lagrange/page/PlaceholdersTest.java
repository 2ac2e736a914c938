package lagrange.page;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.File;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.List;
import org.junit.jupiter.api.Test;

/**
 * 'w' and --page say when data/author.json or data/pic.jpg is still the shipped placeholder, in
 * the message (the window's) and on the console, and write the page all the same (issue 27,
 * item 15).
 */
class PlaceholdersTest {

    private static final String AUTHOR_SAID = "data/author.json still names the shipped placeholder, A. Student:"
            + " put your title, first and LAST name and email in it";
    private static final String PICTURE_SAID = "data/pic.jpg is still the shipped silhouette: put a picture of your face there";

    @Test
    void theShippedFilesAreKnownAsPlaceholders() {
        PageAuthor shipped = PageAuthor.read(new File("data"));
        assertEquals(Placeholders.SHIPPED_NAME, shipped.name(), "the name data/author.json ships with");
        assertEquals(List.of(AUTHOR_SAID, PICTURE_SAID), Placeholders.of(shipped, new File("data/pic.jpg")),
                "the picture's SHA-256 is the shipped one's; after .ci/placeholder-picture, update SHIPPED_PICTURE_SHA256");
    }

    @Test
    void theStudentsOwnFilesAreNot() throws IOException {
        try (PageFolder folder = PageFolder.withAuthor()) {
            assertEquals(List.of(), Placeholders.of(PageAuthor.read(folder.data.toFile()),
                    folder.data.resolve("pic.jpg").toFile()));
            assertEquals(List.of(), Placeholders.of(PageAuthor.read(folder.data.toFile()), new File("no such picture")));
        }
    }

    @Test
    void thePageIsWrittenAllTheSameAndSaysSoOnItsHeaderAndInItsMessage() throws IOException {
        try (PageFolder folder = shipped()) {
            ProjectPage.Result result = folder.write();
            assertTrue(result.written(), result.message());
            assertEquals("wrote pictures/index.html with 0 snapshots: open it in a browser; but " + AUTHOR_SAID
                    + ", and " + PICTURE_SAID, result.message());
            assertTrue(folder.html().contains("<p class=\"problem\">" + Html.escape(AUTHOR_SAID) + "</p>\n"
                    + "<p class=\"problem\">" + PICTURE_SAID + "</p>\n</header>"), folder.html());
        }
    }

    @Test
    void theConsoleHearsItFromTheWindowsKeyAndFromTheCommandLine() throws IOException {
        try (PageFolder folder = shipped()) {
            Files.copy(Path.of("src/lagrange/Neville.java"), folder.working.resolve("src/lagrange/Neville.java"),
                    StandardCopyOption.REPLACE_EXISTING);
            Printed console = new Printed();
            ProjectPage.Result result = ProjectPage.write(folder.working.toFile(), console.stream);
            assertTrue(result.written(), result.message());
            assertEquals(result.message() + "\n", console.text(), "'w' says on the console what the window says");
            assertTrue(console.text().contains(PICTURE_SAID), console.text());
            Printed out = new Printed();
            Printed err = new Printed();
            assertEquals(0, ProjectPage.commandLine(folder.working.toFile(), out.stream, err.stream));
            assertTrue(out.text().contains(AUTHOR_SAID) && out.text().contains(PICTURE_SAID), out.text());
        }
    }

    /** A folder whose data/ is the shipped one's author.json and pic.jpg. */
    private static PageFolder shipped() throws IOException {
        PageFolder folder = new PageFolder();
        Files.copy(Path.of("data/author.json"), folder.data.resolve("author.json"));
        Files.copy(Path.of("data/pic.jpg"), folder.data.resolve("pic.jpg"));
        return folder;
    }
}
