package lagrange.files;

import java.io.File;
import java.io.IOException;
import java.net.URI;
import java.net.URISyntaxException;
import java.net.URL;
import java.nio.file.FileSystem;
import java.nio.file.FileSystems;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.Comparator;
import java.util.List;
import java.util.Map;
import java.util.stream.Stream;

/**
 * Where the sketch's data/ is (author.json, pic.jpg, examples/): the working folder's own when
 * it has one, so a user edits it without touching code; else the defaults built into the
 * program, which the build copies to the classpath's data/. Inside a jar those are copied once
 * to a temporary folder, so that every loader can read them as plain files.
 */
public final class DataFiles {

    /** The folder's name, in the working folder and on the classpath. */
    public static final String FOLDER = "data";
    /** A file every data/ holds, by which the built-in one is found on the classpath. */
    static final String MARKER = "author.json";

    private DataFiles() {
    }

    /**
     * {@code working}/data when it is a folder, else the built-in data/; when the program has
     * none either (run from sources without a build), {@code working}/data all the same, whose
     * missing files the window then names.
     */
    public static File folder(File working) {
        File own = new File(working, FOLDER);
        File builtIn = own.isDirectory() ? null : builtIn(DataFiles.class.getResource("/" + FOLDER + "/" + MARKER));
        return builtIn == null ? own : builtIn;
    }

    /**
     * The data/ folder that holds {@code marker} (its author.json on the classpath): the folder
     * itself on disk, or a plain copy of it when it lies in a jar; null when there is none.
     */
    static File builtIn(URL marker) {
        if (marker == null) {
            return null;
        }
        try {
            URI uri = marker.toURI();
            if ("file".equals(uri.getScheme())) {
                return new File(uri).getParentFile();
            }
            try (FileSystem jar = FileSystems.newFileSystem(uri, Map.of())) {
                return copy(jar.getPath("/" + FOLDER), Files.createTempDirectory("lagrange-data-"));
            }
        } catch (IOException | URISyntaxException unreadable) {
            return null;
        }
    }

    /**
     * Copies the tree under {@code from} (of any file system, a jar's included) into the folder
     * {@code into}, and marks the copies to be deleted when the program ends.
     *
     * @return {@code into}, as a file
     */
    static File copy(Path from, Path into) throws IOException {
        List<Path> tree;
        try (Stream<Path> walk = Files.walk(from)) {
            tree = walk.sorted(Comparator.naturalOrder()).toList();
        }
        into.toFile().deleteOnExit();
        for (Path source : tree) {
            Path target = into.resolve(from.relativize(source).toString());
            // a folder copies as an empty folder, which its entries, listed after it, then fill
            Files.copy(source, target, StandardCopyOption.REPLACE_EXISTING);
            target.toFile().deleteOnExit();
        }
        return into.toFile();
    }
}
