package lagrange.page;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Color;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Base64;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import lagrange.files.ReadProblem;
import lagrange.files.StateLink;
import org.junit.jupiter.api.Test;

class AppletCopyTest {

    /** A web build as WebFolder writes one, from the shipped template and data, into the folder's target/web. */
    private static void build(PageFolder folder) throws IOException {
        Path code = Files.createDirectories(folder.working.resolve("code"));
        Files.writeString(code.resolve(WebFolder.JAVASCRIPT), "main = function () {};");
        WebFolder.write(Path.of("web"), code.resolve(WebFolder.JAVASCRIPT), Path.of("data"), folder.working.resolve("target/web"));
    }

    @Test
    void thePageLinksTheSketchInTheBrowserCopiedBesideItWithTheAuthorsOwnData() throws IOException {
        try (PageFolder folder = PageFolder.withAuthor()) {
            build(folder);
            folder.snapshot("P000", PageFolder.plot(5, "iterative"), Color.RED, Color.RED, Color.RED, Color.RED);
            assertTrue(folder.write().written());
            String html = folder.html();
            assertTrue(html.contains("<a href=\"applet/index.html\">Run it in your browser</a>"), "the top's link");
            Path applet = folder.pictures.resolve("applet");
            assertTrue(Files.isRegularFile(applet.resolve("lagrange.js")) && Files.isRegularFile(applet.resolve("fonts/DejaVuSans.woff2")));
            String page = Files.readString(applet.resolve("index.html"), StandardCharsets.UTF_8);
            assertArrayEquals(Files.readAllBytes(folder.data.resolve("author.json")), bundled(page, "data/author.json"),
                    "the project's author, not the built-in one");
            assertArrayEquals(Files.readAllBytes(folder.data.resolve("pic.jpg")), bundled(page, "data/pic.jpg"), "the project's face");
            assertArrayEquals(Files.readAllBytes(Path.of("data/examples/1-part-a-five-points.json")),
                    bundled(page, "data/examples/1-part-a-five-points.json"), "the examples as built");
            Matcher live = Pattern.compile("<a class=\"live\" href=\"applet/index.html#([^\"]+)\">open it live</a>").matcher(html);
            assertTrue(live.find(), "each snapshot opens live");
            try {
                assertEquals(StateLink.compact(PageFolder.plot(5, "iterative")), StateLink.decode(live.group(1)), "the snapshot's state");
            } catch (ReadProblem bad) {
                throw new AssertionError(bad);
            }
            assertTrue(folder.write().written(), "written again over its own copy");
        }
    }

    @Test
    void withoutAWebBuildThereIsNoLink() throws IOException {
        try (PageFolder folder = PageFolder.withAuthor()) {
            assertTrue(folder.write().written());
            assertFalse(folder.html().contains("Run it in your browser"));
            assertFalse(Files.exists(folder.pictures.resolve("applet")));
        }
    }

    @Test
    void anAppletFolderOfSomeoneElsesIsNotReplaced() throws IOException {
        try (PageFolder folder = PageFolder.withAuthor()) {
            build(folder);
            Files.createDirectories(folder.pictures.resolve("applet"));
            Files.writeString(folder.pictures.resolve("applet/index.html"), "<p>my own page</p>");
            ProjectPage.Result result = folder.write();
            assertFalse(result.written(), result.message());
            assertTrue(result.message().contains("pictures/applet is not one the sketch wrote: move it away"), result.message());
            assertEquals("<p>my own page</p>", Files.readString(folder.pictures.resolve("applet/index.html")));
        }
    }

    @Test
    void aFileIsReplacedInThePageOrAddedToIt() {
        String page = "<body>\n" + WebFolder.element("data/a.json", new byte[] {1}) + "\n</body>";
        assertEquals("<body>\n" + WebFolder.element("data/a.json", new byte[] {2}) + "\n</body>",
                WebFolder.withFile(page, "data/a.json", new byte[] {2}));
        assertEquals("<body>\n" + WebFolder.element("data/b.json", new byte[] {3}) + "\n" + WebFolder.element("data/a.json", new byte[] {1})
                + "\n</body>", WebFolder.withFile(page, "data/b.json", new byte[] {3}));
    }

    private static byte[] bundled(String page, String path) {
        Matcher m = Pattern.compile("data-path=\"" + Pattern.quote(path) + "\">([^<]*)</script>").matcher(page);
        assertTrue(m.find(), path + " in the page");
        return Base64.getDecoder().decode(m.group(1));
    }
}
