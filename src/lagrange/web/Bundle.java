package lagrange.web;

import java.io.File;
import java.io.FileOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.util.Base64;
import java.util.List;
import org.teavm.jso.JSBody;

/**
 * The files the page carries inside itself (the examples, the lesson, the author and the face),
 * each in a {@code <script type="text/plain" class="bundled" data-path="...">} holding its bytes
 * in base64, as {@code lagrange.page.WebFolder} wrote them: a page opened from a folder
 * (file://) may fetch nothing beside it, and base64 keeps every byte as the file had it, so
 * that a file the desktop refuses is refused here with the same words. {@link #unpack} writes
 * them into TeaVM's file system (in memory, the page's own), so that the sketch reads them
 * through java.io.File as the desktop reads its data/ folder: the same code, the same words.
 */
final class Bundle {

    private Bundle() {
    }

    /** The bundled files' paths, such as "data/examples/1-part-a-five-points.json", in the page's order. */
    static List<String> paths() {
        String joined = joinedPaths();
        return joined.isEmpty() ? List.of() : List.of(joined.split("\n"));
    }

    /**
     * Writes every bundled file under {@code folder} (data/examples/... and so on) into the
     * page's in-memory file system. Returns how many.
     */
    static int unpack(File folder) throws IOException {
        List<String> paths = paths();
        for (String path : paths) {
            File file = new File(folder, path);
            File parent = file.getParentFile();
            if (parent != null && !parent.isDirectory() && !parent.mkdirs()) {
                throw new IOException("cannot make " + parent);
            }
            try (OutputStream out = new FileOutputStream(file)) {
                out.write(bytes(path));
            }
        }
        return paths.size();
    }

    /** The bytes of the bundled file at {@code path}, or null when the page has none. */
    static byte[] bytes(String path) {
        String base64 = base64(path);
        return base64 == null ? null : Base64.getDecoder().decode(base64.trim());
    }

    @JSBody(script = "return Array.prototype.map.call(document.querySelectorAll('script.bundled'),"
            + " function (s) { return s.getAttribute('data-path'); }).join('\\n');")
    private static native String joinedPaths();

    @JSBody(params = "path", script = "var all = document.querySelectorAll('script.bundled');"
            + " for (var i = 0; i < all.length; i++) { if (all[i].getAttribute('data-path') === path) {"
            + " return all[i].textContent; } } return null;")
    private static native String base64(String path);
}
