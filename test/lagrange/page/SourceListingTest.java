package lagrange.page;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;

/**
 * source.html, the lecture's "print of your source" (issue 27, item 13): beside source.zip, the
 * Neville code and each part's own files with line numbers, linked from the page, every line
 * escaped as everything else on the page.
 */
class SourceListingTest {

    private static final PageAuthor AUTHOR = new PageAuthor("Projects <1>", PageFolder.HOSTILE_NAME, "", "");

    @Test
    void listsTheNevilleCodeAndEachPartsFilesWithLineNumbers() throws IOException {
        String html = listing(Path.of("src").toRealPath());
        List<String> neville = Files.readAllLines(Path.of("src/lagrange/Neville.java"), StandardCharsets.UTF_8);
        assertTrue(html.contains("<section id=\"neville\">\n<h2>Neville&#39;s algorithm</h2>\n<h3 id=\"lagrange/Neville.java\">"),
                "the Neville code first: " + html.substring(0, 3000));
        assertTrue(html.indexOf("<h3 id=\"lagrange/Subdivision.java\">") < html.indexOf("<h3 id=\"lagrange/CatmullRom.java\">"),
                "Part B from the lecture's subdivision on");
        assertTrue(html.contains("<h3 id=\"lagrange/Neville.java\">src/lagrange/Neville.java</h3>\n<pre>"
                + "<span class=\"line-number\">  1  </span>" + Html.escape(neville.get(0)) + "\n"), html);
        String last = "<span class=\"line-number\">" + neville.size() + "  </span>" + Html.escape(neville.get(neville.size() - 1));
        assertTrue(html.contains(last + "\n</pre>"), "every line, numbered: " + last);
        int sections = -1;
        for (String id : List.of("neville", "part-a", "part-b", "animation", "samples")) {
            int at = html.indexOf("<section id=\"" + id + "\">");
            assertTrue(at > sections, id + " after the one before");
            sections = at;
        }
        for (String file : List.of("lagrange/plot/Pyramid.java", "lagrange/Subdivision.java", "lagrange/curve/Polyline.java",
                "lagrange/animation/Playback.java", "lagrange/samples/NodeSet.java")) {
            assertTrue(html.contains("<h3 id=\"" + file + "\">src/" + file + "</h3>"), file);
        }
        assertFalse(html.contains("src/lagrange/page/"), "the page's own code is no part's: it stays in the zip");
        assertTrue(html.contains(SourceListing.GENERATOR));
        assertTrue(html.contains("<a href=\"source.zip\">source.zip</a>"), "the whole program is in the zip");
    }

    @Test
    void everyLineAndTheAuthorAreEscaped() throws IOException {
        try (PageFolder folder = new PageFolder()) {
            Files.writeString(folder.working.resolve("src/lagrange/Neville.java"),
                    "if (a < b && c > d) { s = \"<b>'\"; }\r\nend\n", StandardCharsets.UTF_8);
            String html = listing(folder.working.resolve("src"));
            assertTrue(html.contains("<span class=\"line-number\">1  </span>if (a &lt; b &amp;&amp; c &gt; d) { s ="
                    + " &quot;&lt;b&gt;&#39;&quot;; }\n<span class=\"line-number\">2  </span>end\n</pre>"), html);
            assertTrue(html.contains("<title>Source: Projects &lt;1&gt; \u2013 &lt;b&gt;Eve &amp; &quot;Mallory&quot;&lt;/b&gt;</title>"),
                    html);
            assertFalse(html.contains("<b>"), "no element from a file: " + html);
            assertTrue(html.contains("<section id=\"part-b\">\n<h2>Part B: the curve by subdivision</h2>\n"
                    + "<p>No file of this part was found.</p>"), html);
        }
    }

    @Test
    void noSourcesWriteNothing() throws IOException {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        assertEquals(0, SourceListing.write(null, AUTHOR, out));
        try (PageFolder folder = new PageFolder()) {
            Files.delete(folder.working.resolve("src/lagrange/Neville.java"));
            assertEquals(0, SourceListing.write(folder.working.resolve("src"), AUTHOR, out), "no part's file");
        }
        assertEquals(0, out.size());
    }

    @Test
    void thePageLinksTheListingWrittenBesideIt() throws IOException {
        try (PageFolder folder = PageFolder.withAuthor()) {
            assertTrue(folder.write().written());
            assertTrue(folder.html().contains("<li>The source to read and print: <a href=\"source.html\">source.html</a>,"
                    + " Neville's algorithm and each part's own files, with line numbers.</li>"), folder.html());
            String listing = Files.readString(folder.pictures.resolve("source.html"), StandardCharsets.UTF_8);
            assertTrue(listing.contains("<h3 id=\"lagrange/Neville.java\">"), listing);
            assertTrue(SourceListing.isOurs(folder.pictures.resolve("source.html").toFile()));
            Files.delete(folder.working.resolve("src/lagrange/Neville.java"));
            Files.delete(folder.pictures.resolve("source.html"));
            folder.write();
            assertFalse(folder.html().contains("source.html"), "no listing, no link: " + folder.html());
            assertFalse(Files.exists(folder.pictures.resolve("source.html")));
        }
    }

    @Test
    void linesEndAtEitherLineEndAndALastOneMakesNoEmptyLine() {
        assertEquals(List.of("a", "b"), SourceListing.lines("a\nb\n"));
        assertEquals(List.of("a", "b"), SourceListing.lines("a\r\nb"));
        assertEquals(List.of("a", "", "b"), SourceListing.lines("a\n\nb"));
        assertEquals(List.of(""), SourceListing.lines(""));
        assertEquals(List.of(""), SourceListing.lines("\n"));
    }

    private static String listing(Path root) throws IOException {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        assertTrue(SourceListing.write(root, AUTHOR, out) > 0);
        return out.toString(StandardCharsets.UTF_8);
    }
}
