package lagrange.page;

import static lagrange.page.PageFolder.plot;
import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Color;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.FileTime;
import java.nio.file.attribute.PosixFilePermission;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.stream.Stream;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;

/**
 * The page as written into a scratch folder, the files it touches: only its own, replaced and
 * readable to a web server, never a file it did not write; the folder made or refused by name,
 * and the command line's words and status.
 */
class ProjectPageFilesTest {

    @Test
    void neverTouchesASnapshotOrAnyOtherFile() throws IOException {
        try (PageFolder folder = PageFolder.withAuthor()) {
            folder.snapshot("P000", plot(5, "recursive"), Color.RED, Color.RED, Color.RED, Color.RED);
            folder.snapshot("P001", "{broken", Color.RED, Color.RED, Color.RED, Color.RED);
            Files.writeString(folder.pictures.resolve("notes.txt"), "mine");
            Files.writeString(folder.pictures.resolve("readme-page.png"), "not even a png");
            Map<Path, byte[]> before = contents(folder.pictures);
            FileTime old = FileTime.fromMillis(1_000_000_000_000L);
            for (Path file : before.keySet()) {
                Files.setLastModifiedTime(file, old);
            }
            folder.write();
            folder.write();
            Map<Path, byte[]> after = contents(folder.pictures);
            for (Map.Entry<Path, byte[]> file : before.entrySet()) {
                assertArrayEquals(file.getValue(), after.get(file.getKey()), file.getKey() + " unchanged");
                assertEquals(old, Files.getLastModifiedTime(file.getKey()), file.getKey() + " not even rewritten");
            }
            List<String> added = new ArrayList<>();
            after.keySet().stream().filter(p -> !before.containsKey(p)).forEach(p -> added.add(p.getFileName().toString()));
            assertEquals(List.of("face.jpg", "index.html", "source.html", "source.zip"), added.stream().sorted().toList(),
                    "only its own four files, and no temporary one left");
        }
    }

    @Test
    void replacesItsOwnFilesAndMakesThemReadableToAWebServer() throws IOException {
        try (PageFolder folder = PageFolder.withAuthor()) {
            folder.write();
            folder.author("{\"name\": \"Second Writing\"}");
            PageFolder.jpeg(folder.data.resolve("pic.jpg"), 40, 50, Color.RED, Color.RED, Color.RED, Color.RED);
            ProjectPage.Result again = folder.write();
            assertTrue(again.written(), again.message());
            assertTrue(folder.html().contains("Second Writing"), folder.html());
            assertArrayEquals(Files.readAllBytes(folder.data.resolve("pic.jpg")),
                    Files.readAllBytes(folder.pictures.resolve("face.jpg")), "the new face");
            for (String own : List.of("index.html", "face.jpg", "source.zip", "source.html")) {
                assertTrue(Files.getPosixFilePermissions(folder.pictures.resolve(own)).contains(PosixFilePermission.OTHERS_READ),
                        own + " is readable by all, as the folder's other files");
            }
        }
    }

    @Test
    void refusesToReplaceAFileItDidNotWrite() throws IOException {
        for (String foreign : List.of("index.html", "face.jpg", "source.zip", "source.html")) {
            try (PageFolder folder = PageFolder.withAuthor()) {
                Files.writeString(folder.pictures.resolve(foreign), "the student's own");
                Map<Path, byte[]> before = contents(folder.pictures);
                ProjectPage.Result result = folder.write();
                assertFalse(result.written(), foreign);
                assertEquals("cannot write the page: pictures/" + foreign
                        + " is not one the sketch wrote: move it away and write the page again", result.message());
                Map<Path, byte[]> after = contents(folder.pictures);
                assertEquals(before.keySet(), after.keySet(), "nothing written beside " + foreign);
                assertArrayEquals(before.get(folder.pictures.resolve(foreign)), after.get(folder.pictures.resolve(foreign)));
            }
        }
    }

    @Test
    void aPageOfTheStudentsOwnInAnotherEncodingIsNotReplaced() throws IOException {
        try (PageFolder folder = PageFolder.withAuthor()) {
            byte[] latin1 = "<html>Zo\u00eb".getBytes(java.nio.charset.StandardCharsets.ISO_8859_1);
            Files.write(folder.pictures.resolve("index.html"), latin1);
            assertFalse(folder.write().written());
            assertArrayEquals(latin1, Files.readAllBytes(folder.pictures.resolve("index.html")));
        }
    }

    @Test
    void aFaceCopyEqualToThePictureIsItsOwnEvenWithoutThePage() throws IOException {
        try (PageFolder folder = PageFolder.withAuthor()) {
            folder.write();
            Files.delete(folder.pictures.resolve("index.html"));
            assertTrue(folder.write().written(), "face.jpg is data/pic.jpg's copy");
            Files.delete(folder.pictures.resolve("index.html"));
            Files.writeString(folder.pictures.resolve("face.jpg"), "changed since");
            assertFalse(folder.write().written(), "neither the page's nor the picture's");
        }
    }

    @Test
    void makesThePicturesFolderOrSaysWhyNot() throws IOException {
        try (PageFolder folder = PageFolder.withAuthor()) {
            Path missing = folder.working.resolve("new/pictures");
            ProjectPage.Result made = ProjectPage.write(folder.data.toFile(), missing.toFile(), null, folder.working.toFile());
            assertTrue(made.written() && Files.isRegularFile(missing.resolve("index.html")), made.message());
            Path blocked = folder.working.resolve("file/pictures");
            Files.writeString(folder.working.resolve("file"), "a file, not a folder");
            ProjectPage.Result refused = ProjectPage.write(folder.data.toFile(), blocked.toFile(), null, folder.working.toFile());
            assertEquals(new ProjectPage.Result(false, "cannot write the page: " + blocked + " cannot be made"), refused);
        }
    }

    @Test
    void aFolderItCannotWriteIsSaid() throws IOException {
        // a folder that even root cannot write into; pictures/ made read-only would not stop root
        Path unwritable = Path.of("/proc/self");
        Assumptions.assumeTrue(Files.isDirectory(unwritable), "no /proc here");
        try (PageFolder folder = PageFolder.withAuthor()) {
            ProjectPage.Result result = ProjectPage.write(folder.data.toFile(), unwritable.toFile(), null,
                    folder.working.toFile());
            assertFalse(result.written());
            assertTrue(result.message().startsWith("cannot write the page: a file in /proc/self could not be written or read ("),
                    result.message());
        }
    }

    @Test
    void theCommandLineSaysWhatItDidAndEndsWithItsStatus() throws IOException {
        try (PageFolder folder = PageFolder.withAuthor()) {
            Printed out = new Printed();
            Printed err = new Printed();
            assertEquals(0, ProjectPage.commandLine(folder.working.toFile(), out.stream, err.stream));
            assertEquals("wrote pictures/index.html with 0 snapshots: open it in a browser\n", out.text());
            assertEquals("", err.text());
            Files.writeString(folder.pictures.resolve("index.html"), "mine");
            assertEquals(1, ProjectPage.commandLine(folder.working.toFile(), out.stream, err.stream));
            assertTrue(err.text().startsWith("cannot write the page: pictures/index.html is not one"), err.text());
        }
    }

    private static Map<Path, byte[]> contents(Path folder) throws IOException {
        Map<Path, byte[]> contents = new LinkedHashMap<>();
        try (Stream<Path> files = Files.list(folder)) {
            for (Path file : files.sorted().toList()) {
                contents.put(file, Files.readAllBytes(file));
            }
        }
        return contents;
    }
}
