package lagrange.page;

import java.io.File;
import java.io.IOException;
import java.net.URI;
import java.net.URISyntaxException;
import java.net.URL;
import java.nio.charset.StandardCharsets;
import java.nio.file.FileSystem;
import java.nio.file.FileSystems;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.List;
import java.util.Map;
import java.util.stream.Stream;
import lagrange.files.StateLink;

/**
 * The sketch for a browser beside the project page, as pictures/applet/: the web build (the
 * project's target/web/ when it has one, else the copy inside the jar, applet/), with the
 * author and the face of the data the page is written from in place of the built-in ones. The
 * page then links it ("Run it in your browser") and each snapshot's state in it ("open it live").
 */
public final class AppletCopy {

    static final String FOLDER = "applet";
    static final String PAGE = FOLDER + "/index.html";
    /** What marks a page of ours: a copy of any other page there is refused, not replaced. */
    static final String MARK = "class=\"bundled\" data-path=\"data/author.json\"";

    private AppletCopy() {
    }

    /**
     * Copies the build into {@code pictures}/applet/ with {@code data}'s author.json and pic.jpg:
     * {@code working}/target/web/, else the one {@code builtIn} (the jar's applet/index.html) is in;
     * false, copying nothing, when there is neither.
     *
     * @throws IOException when a file cannot be copied, or applet/ holds a page the sketch did not write
     */
    static boolean write(File working, File data, File pictures, URL builtIn) throws IOException {
        File into = new File(pictures, FOLDER);
        File page = new File(into, "index.html");
        if (into.exists() && !(page.isFile() && Files.readString(page.toPath(), StandardCharsets.ISO_8859_1).contains(MARK))) {
            throw new IOException(pictures.getName() + "/" + FOLDER + " is not one the sketch wrote: move it away");
        }
        File built = new File(working, "target/web");
        if (new File(built, "index.html").isFile()) {
            copyTree(built.toPath(), into.toPath());
        } else if (builtIn == null || !copyBuiltIn(builtIn, into.toPath())) {
            return false;
        }
        String html = Files.readString(page.toPath(), StandardCharsets.UTF_8);
        for (String name : List.of("author.json", "pic.jpg")) {
            File own = new File(data, name);
            if (own.isFile()) {
                html = WebFolder.withFile(html, "data/" + name, Files.readAllBytes(own.toPath()));
            }
        }
        Files.writeString(page.toPath(), html, StandardCharsets.UTF_8);
        return true;
    }

    /** The address in the copy that opens the snapshot {@code json} holds; "" when it cannot be read. */
    static String live(File json) {
        try {
            return PAGE + "#" + StateLink.encode(Files.readString(json.toPath(), StandardCharsets.UTF_8));
        } catch (IOException | RuntimeException unreadable) {
            return "";
        }
    }

    /** The jar's applet/ (or the classpath's) whose index.html is {@code marker}, copied; false when it cannot be. */
    private static boolean copyBuiltIn(URL marker, Path into) throws IOException {
        try {
            URI uri = marker.toURI();
            if ("file".equals(uri.getScheme())) {
                copyTree(Path.of(uri).getParent(), into);
                return true;
            }
            try (FileSystem jar = FileSystems.newFileSystem(uri, Map.of())) {
                copyTree(jar.getPath("/" + FOLDER), into);
                return true;
            }
        } catch (URISyntaxException unreadable) {
            return false;
        }
    }

    /** Copies the tree {@code from} (a folder, or one inside the jar) into {@code into}, replacing what is there. */
    public static void copyTree(Path from, Path into) throws IOException {
        try (Stream<Path> tree = Files.walk(from)) {
            for (Path source : tree.sorted().toList()) {
                Path target = into.resolve(from.relativize(source).toString());
                if (Files.isDirectory(source)) {
                    Files.createDirectories(target);
                } else {
                    Files.copy(source, target, StandardCopyOption.REPLACE_EXISTING);
                }
            }
        }
    }
}
