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

/** The page as written into a scratch folder: what it holds, and the files it touches. */
class ProjectPageTest {

    @Test
    void aSnapshotsVectorPictureIsLinkedAndPrintedInPlaceOfItsJpeg() throws IOException {
        try (PageFolder folder = PageFolder.withAuthor()) {
            folder.snapshot("P000", "{\"mode\": \"function plot\", \"constraints\": [], \"n\": 0}", java.awt.Color.RED, java.awt.Color.RED, java.awt.Color.RED, java.awt.Color.RED);
            folder.snapshot("P001", "{\"mode\": \"function plot\", \"constraints\": [], \"n\": 0}", java.awt.Color.RED, java.awt.Color.RED, java.awt.Color.RED, java.awt.Color.RED);
            Files.writeString(folder.pictures.resolve("P001.svg"), "<svg xmlns=\"http://www.w3.org/2000/svg\"/>");
            folder.write();
            String html = folder.html();
            assertTrue(html.contains("<a href=\"P001.svg\">P001.svg</a>: vector picture, for printing"), html);
            assertTrue(html.contains("<img class=\"print\" src=\"P001.svg\""), html);
            assertTrue(html.contains("<img class=\"screen\" src=\"P001.jpg\""), html);
            assertFalse(html.contains("P000.svg"), "no link to a vector picture that is not there: " + html);
            assertTrue(html.contains("figure img.screen { display: none; }"), "printed: the SVG, not the JPEG");
        }
    }

    @Test
    void holdsTheAuthorEscapedAndTheEmail() throws IOException {
        try (PageFolder folder = PageFolder.withAuthor()) {
            ProjectPage.Result result = folder.write();
            assertTrue(result.written(), result.message());
            assertEquals("wrote pictures/index.html with 0 snapshots: open it in a browser", result.message());
            String html = folder.html();
            assertTrue(html.startsWith("<!DOCTYPE html>\n<html lang=\"en\">"), html);
            String escaped = "&lt;b&gt;Eve &amp; &quot;Mallory&quot;&lt;/b&gt;";
            assertTrue(html.contains("<title>Projects for CS3451 Fall 2011 \u2013 " + escaped + "</title>"), html);
            assertTrue(html.contains("<h1>Projects for CS3451 Fall 2011</h1>"), html);
            assertTrue(html.contains("<p class=\"name\">" + escaped + "</p>"), html);
            assertFalse(html.contains(PageFolder.HOSTILE_NAME), "never as markup");
            assertTrue(html.contains("<p class=\"email\"><a href=\"mailto:" + PageFolder.EMAIL + "\">" + PageFolder.EMAIL
                    + "</a></p>"), html);
            assertFalse(html.contains("<script"), "no script");
            assertTrue(html.contains("No snapshots yet"), html);
        }
    }

    @Test
    void leavesTheEmailOutWhenAuthorJsonHasNone() throws IOException {
        try (PageFolder folder = new PageFolder()) {
            folder.author("{\"title\": \"T\", \"name\": \"Ann Lee\"}");
            folder.write();
            String html = folder.html();
            assertTrue(html.contains("<p class=\"name\">Ann Lee</p>"), html);
            assertFalse(html.contains("class=\"email\""), html);
            assertFalse(html.contains("mailto:"), html);
        }
    }

    @Test
    void anAddressThatIsNoPlainAddressIsShownNotLinked() throws IOException {
        try (PageFolder folder = new PageFolder()) {
            folder.author("{\"name\": \"Ann\", \"email\": \"ann at example dot org?x\"}");
            folder.write();
            assertTrue(folder.html().contains("<p class=\"email\">ann at example dot org?x</p>"), folder.html());
        }
    }

    @Test
    void listsTheSnapshotsNewestFirstWithTheirCaptionsAndJson() throws IOException {
        try (PageFolder folder = PageFolder.withAuthor()) {
            folder.snapshot("P000", plot(5, "recursive"), Color.RED, Color.RED, Color.RED, Color.RED);
            folder.snapshot("P002", plot(3, "iterative"), Color.BLUE, Color.BLUE, Color.BLUE, Color.BLUE);
            folder.snapshot("P010", "{\"mode\": \"animation\", \"keyframes\": [{}, {}]}",
                    Color.GREEN, Color.GREEN, Color.GREEN, Color.GREEN);
            assertEquals("wrote pictures/index.html with 3 snapshots: open it in a browser", folder.write().message());
            String html = folder.html();
            int p010 = html.indexOf("<img src=\"P010.jpg\"");
            int p002 = html.indexOf("<img src=\"P002.jpg\"");
            int p000 = html.indexOf("<img src=\"P000.jpg\"");
            assertTrue(0 < p002 && p002 < p000 && p000 < p010, "Part A newest first, then the animation: " + html);
            assertTrue(html.contains("<img src=\"P002.jpg\" alt=\"Snapshot P002: function plot, 3 points, iterative\""
                    + " width=\"300\" height=\"200\">"), html);
            assertTrue(html.contains("<span class=\"snapshot-name\">P000</span>: function plot, 5 points, recursive<br>\n"
                    + "<a href=\"P000.json\">P000.json</a></figcaption>"), html);
            assertTrue(html.contains("animation, 2 keyframes"), html);
            assertTrue(html.contains("<p>3 snapshots, part by part, newest first in each"), html);
            assertTrue(html.contains("java -jar lagrange-neville.jar P010.json"), "the newest as the example: " + html);
        }
    }

    @Test
    void aSnapshotWithABrokenOrMissingJsonKeepsItsPictureAndSaysSo() throws IOException {
        try (PageFolder folder = PageFolder.withAuthor()) {
            folder.snapshot("P001", "{\"mode\": \"function plot\", ", Color.RED, Color.RED, Color.RED, Color.RED);
            folder.snapshot("P002", null, Color.RED, Color.RED, Color.RED, Color.RED);
            Files.write(folder.pictures.resolve("P003.jpg"), new byte[] {1, 2, 3});
            assertEquals("wrote pictures/index.html with 3 snapshots: open it in a browser", folder.write().message());
            String html = folder.html();
            assertTrue(html.contains("<img src=\"P003.jpg\" alt=\"Snapshot P003: no P003.json beside this picture,"
                    + " so what it shows is unknown\">"), "no size for what is no picture: " + html);
            assertTrue(html.contains("<img src=\"P001.jpg\" alt=\"Snapshot P001: P001.json could not be read (is not valid JSON at"
                    + " character 27: the text ends too soon), so what it shows is unknown\""), html);
            assertTrue(html.contains("<a href=\"P001.json\">"), "the broken file is still linked: " + html);
            assertTrue(html.contains("<img src=\"P002.jpg\" alt=\"Snapshot P002: no P002.json beside this picture,"), html);
            assertFalse(html.contains("href=\"P002.json\""), html);
        }
    }

    @Test
    void showsTheFaceTheSourceTheJarAndTheExplanation() throws IOException {
        try (PageFolder folder = PageFolder.withAuthor()) {
            Files.writeString(folder.pictures.resolve(ProjectPage.JAR), "a jar");
            folder.write();
            String html = folder.html();
            assertTrue(html.contains("<img class=\"face\" src=\"face.jpg\" alt=\"The face of &lt;b&gt;Eve"), html);
            assertTrue(html.contains("width=\"90\" height=\"120\""), "the face's own size: " + html);
            assertArrayEquals(Files.readAllBytes(folder.data.resolve("pic.jpg")),
                    Files.readAllBytes(folder.pictures.resolve("face.jpg")));
            assertTrue(html.contains("<a href=\"source.zip\">source.zip</a>, the 2 files of src/."), html);
            assertTrue(Files.size(folder.pictures.resolve("source.zip")) > 0);
            assertTrue(html.contains("<a href=\"lagrange-neville.jar\">lagrange-neville.jar</a>"), html);
            assertTrue(html.contains("<h3>Blend</h3>\n<p>Lerp, then <strong>lerp</strong> the lerps.</p>"), html);
            assertFalse(html.contains("face picture") || html.contains("not a picture"), "no word of a missing face: " + html);
        }
    }

    @Test
    void saysWhatIsMissing() throws IOException {
        try (PageFolder folder = new PageFolder()) {
            Files.delete(folder.working.resolve("src/lagrange/page/ProjectPage.java"));
            Files.delete(folder.working.resolve("src/lagrange/Neville.java"));
            assertTrue(folder.write().written());
            String html = folder.html();
            assertTrue(html.contains("<h1>" + PageAuthor.DEFAULT_TITLE.replace("'", "&#39;") + "</h1>"), html);
            assertTrue(html.contains("no face picture: put one in data/pic.jpg"), html);
            assertFalse(html.contains("class=\"face\""), html);
            assertTrue(html.contains("The source code was not found"), html);
            assertFalse(Files.exists(folder.pictures.resolve("source.zip")), "an empty src/ makes no zip");
            assertTrue(html.contains("put lagrange-neville.jar beside this page"), html);
            assertTrue(html.contains("No explanation yet: write it in data/explanation.md"), html);
            Files.writeString(folder.data.resolve("pic.jpg"), "not a picture");
            folder.write();
            assertTrue(folder.html().contains("<p class=\"problem\">data/pic.jpg is not a picture a browser shows"
                    + " (JPEG, PNG or GIF)</p>"),
                    folder.html());
            assertFalse(Files.exists(folder.pictures.resolve("face.jpg")));
        }
    }

    @Test
    void aBrokenAuthorJsonIsSaidOnThePage() throws IOException {
        try (PageFolder folder = new PageFolder()) {
            folder.author("{\"name\": <b>}");
            folder.write();
            assertTrue(folder.html().contains("<p class=\"problem\">data/author.json could not be read: is not valid JSON at character 10:"
                    + " a value expected</p>"), folder.html());
        }
    }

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
    void oneSnapshotIsSaidSo() throws IOException {
        try (PageFolder folder = PageFolder.withAuthor()) {
            folder.snapshot("P004", null, Color.RED, Color.RED, Color.RED, Color.RED);
            assertEquals("wrote pictures/index.html with 1 snapshot: open it in a browser", folder.write().message());
            assertTrue(folder.html().contains("<p>1 snapshot, part by part, newest first in each"), folder.html());
            assertTrue(folder.html().contains("java -jar lagrange-neville.jar P004.json"), folder.html());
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
    void anExplanationInAnotherEncodingStillShows() throws IOException {
        try (PageFolder folder = PageFolder.withAuthor()) {
            Files.write(folder.data.resolve("explanation.md"), new byte[] {'N', 'a', (byte) 0xEF, 'v', 'e'});
            assertTrue(folder.write().written());
            assertTrue(folder.html().contains("<p>Na\uFFFDve</p>"), folder.html());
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
