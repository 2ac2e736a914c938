package lagrange.page;

import static lagrange.page.PageFolder.plot;
import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Color;
import java.io.IOException;
import java.nio.file.Files;
import org.junit.jupiter.api.Test;

/**
 * The page as written into a scratch folder, what it holds: the author, the snapshots with their
 * captions and files, the face, the source, the jar and the explanation, and what is missing.
 */
class ProjectPageContentTest {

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
    void oneSnapshotIsSaidSo() throws IOException {
        try (PageFolder folder = PageFolder.withAuthor()) {
            folder.snapshot("P004", null, Color.RED, Color.RED, Color.RED, Color.RED);
            assertEquals("wrote pictures/index.html with 1 snapshot: open it in a browser", folder.write().message());
            assertTrue(folder.html().contains("<p>1 snapshot, part by part, newest first in each"), folder.html());
            assertTrue(folder.html().contains("java -jar lagrange-neville.jar P004.json"), folder.html());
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
}
