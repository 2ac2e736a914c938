package lagrange.page;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.ArrayList;
import java.util.Base64;
import java.util.List;
import java.util.stream.Stream;

/**
 * The sketch for a browser as a folder that needs nothing outside it: index.html (from the
 * template web/index.html), the code TeaVM compiled, the faces (fonts/*.woff2) and, inside the
 * page, every data file the sketch reads (the author, the face, the examples, the lesson), each
 * in base64 in a {@code <script type="text/plain" class="bundled">}, because a page opened from
 * a folder (file://) may fetch nothing beside it. The code is JavaScript (lagrange.js, loaded by
 * a script element, which file:// allows) or WebAssembly (lagrange.wasm, whose runtime would
 * fetch it: so its bytes go inside the page too). The build runs {@link #main}.
 */
public final class WebFolder {

    /** Where in the template the bundled files go, and where the code is loaded. */
    static final String BUNDLED_MARK = "<!-- lagrange: bundled files -->";
    static final String CODE_MARK = "<!-- lagrange: code -->";
    static final String JAVASCRIPT = "lagrange.js";
    static final String WASM = "lagrange.wasm";
    static final String WASM_RUNTIME = "lagrange.wasm-runtime.js";
    static final String FONTS = "fonts";
    /** The data files the sketch reads, relative to data/: the rest (explanation.md) is the project page's. */
    static final List<String> READ = List.of("author.json", "pic.jpg", "examples", "lesson");

    private WebFolder() {
    }

    /**
     * {@code web/ target/web-code/lagrange.js data/ target/web/}: the template's folder, the
     * compiled code (lagrange.js, or lagrange.wasm with its runtime beside it), the data, where to write.
     */
    public static void main(String[] args) throws IOException {
        if (args.length < 4) {
            throw new IllegalArgumentException("WebFolder takes TEMPLATE_FOLDER CODE_FILE DATA_FOLDER OUT_FOLDER...");
        }
        for (int out = 3; out < args.length; out++) {
            write(Path.of(args[0]), Path.of(args[1]), Path.of(args[2]), Path.of(args[out]));
        }
    }

    /**
     * Writes {@code out}: index.html made from {@code template}/index.html with {@code data}'s
     * files bundled and the code loaded, the faces of {@code template}/fonts and the code beside
     * it. {@code code} is lagrange.js, or lagrange.wasm (its runtime beside it), whose bytes go
     * into the page. Files of {@code out} of other names are left alone.
     */
    public static void write(Path template, Path code, Path data, Path out) throws IOException {
        Files.createDirectories(out.resolve(FONTS));
        try (Stream<Path> faces = Files.list(template.resolve(FONTS))) {
            for (Path face : faces.filter(f -> f.getFileName().toString().endsWith(".woff2")).sorted().toList()) {
                Files.copy(face, out.resolve(FONTS).resolve(face.getFileName()), StandardCopyOption.REPLACE_EXISTING);
            }
        }
        boolean wasm = code.getFileName().toString().equals(WASM);
        if (wasm) {
            Files.copy(code.resolveSibling(WASM_RUNTIME), out.resolve(WASM_RUNTIME), StandardCopyOption.REPLACE_EXISTING);
            Files.deleteIfExists(out.resolve(JAVASCRIPT));
        } else {
            Files.copy(code, out.resolve(JAVASCRIPT), StandardCopyOption.REPLACE_EXISTING);
            Files.deleteIfExists(out.resolve(WASM_RUNTIME));
        }
        String page = Files.readString(template.resolve("index.html"), StandardCharsets.UTF_8);
        page = replaceMark(page, BUNDLED_MARK, bundled(data));
        page = replaceMark(page, CODE_MARK, wasm ? wasmLoader(Files.readAllBytes(code)) : JAVASCRIPT_LOADER);
        Files.writeString(out.resolve("index.html"), page, StandardCharsets.UTF_8);
    }

    private static final String JAVASCRIPT_LOADER = "<script src=\"" + JAVASCRIPT + "\"></script>\n<script>main([]);</script>";

    /** What a browser that cannot load the module says instead of a blank page (the reason follows, as text). */
    public static final String UNSUPPORTED = "This browser cannot run the sketch: it needs WebAssembly GC, which Chrome and Edge"
            + " have from version 119, Firefox from 120 and Safari from 18.2. Open this page in a newer browser.";

    /**
     * The runtime beside the page, and the module's bytes inside it, handed over as bytes so that
     * nothing is fetched; where the browser refuses the module (no WebAssembly GC), the page says
     * so in words in place of the canvas.
     */
    private static String wasmLoader(byte[] module) {
        return "<script type=\"text/plain\" id=\"wasm\">" + Base64.getEncoder().encodeToString(module) + "</script>\n"
                + "<script src=\"" + WASM_RUNTIME + "\"></script>\n"
                + "<script>(function () {\n"
                + "  function unsupported(why) {\n"
                + "    var said = document.getElementById('unsupported');\n"
                + "    said.textContent = '" + UNSUPPORTED + " (' + why + ')';\n"
                + "    said.hidden = false;\n"
                + "    document.getElementById('stage').hidden = true;\n"
                + "  }\n"
                + "  try {\n"
                + "    var text = atob(document.getElementById('wasm').textContent.trim());\n"
                + "    var bytes = new Uint8Array(text.length);\n"
                + "    for (var i = 0; i < text.length; i++) { bytes[i] = text.charCodeAt(i); }\n"
                + "    TeaVM.wasmGC.load(bytes).then(function (teavm) { teavm.exports.main([]); },\n"
                + "        function (refused) { unsupported(String(refused)); });\n"
                + "  } catch (refused) {\n"
                + "    unsupported(String(refused));\n"
                + "  }\n"
                + "})();</script>";
    }

    /** One script element a data file, in the order of {@link #READ} and by name within a folder. */
    static String bundled(Path data) throws IOException {
        StringBuilder out = new StringBuilder();
        for (String relative : READ) {
            for (Path file : files(data.resolve(relative))) {
                String path = "data/" + data.relativize(file).toString().replace('\\', '/');
                out.append(element(path, Files.readAllBytes(file))).append('\n');
            }
        }
        return out.toString().stripTrailing();
    }

    /** The element holding one bundled file: its path escaped as an attribute, its bytes as base64, which holds no '<'. */
    static String element(String path, byte[] bytes) {
        return "<script type=\"text/plain\" class=\"bundled\" data-path=\"" + Html.escape(path) + "\">"
                + Base64.getEncoder().encodeToString(bytes) + "</script>";
    }

    /** The page with the bundled file at {@code path} holding {@code bytes} (added before the others when it had none). */
    static String withFile(String page, String path, byte[] bytes) {
        String start = "<script type=\"text/plain\" class=\"bundled\" data-path=\"" + Html.escape(path) + "\">";
        int at = page.indexOf(start);
        if (at < 0) {
            int first = page.indexOf("<script type=\"text/plain\" class=\"bundled\"");
            int where = first < 0 ? page.indexOf("</body>") : first;
            return page.substring(0, where) + element(path, bytes) + "\n" + page.substring(where);
        }
        int end = page.indexOf("</script>", at) + "</script>".length();
        return page.substring(0, at) + element(path, bytes) + page.substring(end);
    }

    private static List<Path> files(Path fileOrFolder) throws IOException {
        if (Files.isRegularFile(fileOrFolder)) {
            return List.of(fileOrFolder);
        }
        if (!Files.isDirectory(fileOrFolder)) {
            return List.of();
        }
        try (Stream<Path> inside = Files.list(fileOrFolder)) {
            return new ArrayList<>(inside.filter(f -> Files.isRegularFile(f) && f.getFileName().toString().endsWith(".json"))
                    .sorted().toList());
        }
    }

    private static String replaceMark(String page, String mark, String with) {
        int at = page.indexOf(mark);
        if (at < 0) {
            throw new UncheckedIOException(new IOException("the template has no " + mark));
        }
        return page.substring(0, at) + with + page.substring(at + mark.length());
    }
}
