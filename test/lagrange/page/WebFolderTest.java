package lagrange.page;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Base64;
import java.util.List;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class WebFolderTest {

    private static final Pattern BUNDLED = Pattern.compile(
            "<script type=\"text/plain\" class=\"bundled\" data-path=\"([^\"]*)\">([^<]*)</script>");

    @TempDir
    Path folder;
    private Path code;
    private Path data;
    private Path out;

    @BeforeEach
    void made() throws IOException {
        code = Files.createDirectories(folder.resolve("code"));
        Files.writeString(code.resolve(WebFolder.JAVASCRIPT), "main = function () {};");
        data = Files.createDirectories(folder.resolve("data"));
        Files.writeString(data.resolve("author.json"), "{\"name\": \"</script><b>Eve</b>\"}");
        Files.write(data.resolve("pic.jpg"), new byte[] {(byte) 0xFF, (byte) 0xD8, 0, 1, 2});
        Files.writeString(data.resolve("explanation.md"), "# the project page's, not the sketch's");
        Files.createDirectories(data.resolve("examples"));
        Files.writeString(data.resolve("examples/2-b.json"), "{\"b\": 2}");
        Files.writeString(data.resolve("examples/1-a.json"), "{\"a\": 1}");
        Files.writeString(data.resolve("examples/notes.txt"), "not a state");
        Files.createDirectories(data.resolve("lesson"));
        Files.write(data.resolve("lesson/01-bad.json"), new byte[] {(byte) 0xFE, (byte) 0xFF, 0, '{'});
        out = folder.resolve("out");
    }

    @Test
    void theShippedTemplateGetsEveryFileTheSketchReadsByteForByteInOrder() throws IOException {
        WebFolder.write(Path.of("web"), code.resolve(WebFolder.JAVASCRIPT), data, out);
        String page = Files.readString(out.resolve("index.html"), StandardCharsets.UTF_8);
        List<String> paths = new ArrayList<>();
        Matcher bundled = BUNDLED.matcher(page);
        while (bundled.find()) {
            paths.add(bundled.group(1));
            byte[] bytes = Base64.getDecoder().decode(bundled.group(2));
            assertArrayEquals(Files.readAllBytes(data.resolve(bundled.group(1).substring("data/".length()))), bytes,
                    bundled.group(1) + " as its file holds it");
        }
        assertEquals(List.of("data/author.json", "data/pic.jpg", "data/examples/1-a.json", "data/examples/2-b.json",
                "data/lesson/01-bad.json"), paths);
        assertFalse(page.contains("<b>Eve"), "a file's text never reaches the page as HTML");
        assertFalse(page.contains("lagrange: "), "both marks replaced");
        assertTrue(page.contains("<script src=\"lagrange.js\"></script>\n<script>main([]);</script>"), "the code loaded");
        assertEquals("main = function () {};", Files.readString(out.resolve(WebFolder.JAVASCRIPT)));
        for (String face : List.of("DejaVuSans.woff2", "DejaVuSans-Bold.woff2", "DejaVuSansMono.woff2")) {
            assertArrayEquals(Files.readAllBytes(Path.of("web/fonts", face)), Files.readAllBytes(out.resolve("fonts").resolve(face)), face);
        }
    }

    @Test
    void thePageLoadsNothingButFilesBesideIt() throws IOException {
        WebFolder.write(Path.of("web"), code.resolve(WebFolder.JAVASCRIPT), data, out);
        String page = Files.readString(out.resolve("index.html"), StandardCharsets.UTF_8);
        Matcher links = Pattern.compile("(?:src|href)\\s*=\\s*\"([^\"]*)\"|url\\('([^']*)'\\)").matcher(page);
        int seen = 0;
        while (links.find()) {
            String link = links.group(1) != null ? links.group(1) : links.group(2);
            assertFalse(link.contains(":") || link.startsWith("/"), "a relative link, not " + link);
            assertTrue(Files.isRegularFile(out.resolve(link)), link + " is in the folder");
            seen++;
        }
        assertEquals(4, seen, "the three faces and the code");
    }

    @Test
    void webAssemblyGoesInsideThePageWithItsRuntimeBesideIt() throws IOException {
        Files.write(code.resolve(WebFolder.WASM), new byte[] {0, 'a', 's', 'm', 1, 0, 0, 0});
        Files.writeString(code.resolve(WebFolder.WASM_RUNTIME), "var TeaVM = {};");
        Files.createDirectories(out);
        Files.writeString(out.resolve(WebFolder.JAVASCRIPT), "an older build's");
        WebFolder.write(Path.of("web"), code.resolve(WebFolder.WASM), data, out);
        String page = Files.readString(out.resolve("index.html"), StandardCharsets.UTF_8);
        assertTrue(page.contains("<script type=\"text/plain\" id=\"wasm\">AGFzbQEAAAA=</script>"), "the module's bytes");
        assertTrue(page.contains("<script src=\"" + WebFolder.WASM_RUNTIME + "\"></script>"));
        assertTrue(page.contains("TeaVM.wasmGC.load(bytes)"), "handed over as bytes: nothing fetched");
        assertFalse(Files.exists(out.resolve(WebFolder.JAVASCRIPT)), "no JavaScript build left to confuse");
        assertFalse(Files.exists(out.resolve(WebFolder.WASM)), "the module only inside the page");
    }

    @Test
    void aTemplateWithoutItsMarksIsRefusedByName() throws IOException {
        Path template = Files.createDirectories(folder.resolve("template/fonts"));
        Files.writeString(template.resolveSibling("index.html"), "<html>" + WebFolder.BUNDLED_MARK + "</html>");
        UncheckedIOException refused = assertThrows(UncheckedIOException.class,
                () -> WebFolder.write(template.getParent(), code.resolve(WebFolder.JAVASCRIPT), data, out));
        assertEquals("the template has no " + WebFolder.CODE_MARK, refused.getCause().getMessage());
    }

    @Test
    void aPathIsEscapedAsAnAttribute() {
        assertEquals("<script type=\"text/plain\" class=\"bundled\" data-path=\"data/&quot;&lt;x&gt;.json\">AQI=</script>",
                WebFolder.element("data/\"<x>.json", new byte[] {1, 2}));
    }
}
