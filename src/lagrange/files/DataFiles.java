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
import java.util.Arrays;
import java.util.Comparator;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.stream.Stream;

/**
 * Where the sketch's data (author.json, pic.jpg, examples/) is, file by file: the working
 * folder's data/ where it holds the file, so a user edits it without touching code; else the
 * defaults built into the program, which the build copies to the classpath's data/. So a user's
 * own author.json hides neither the built-in picture nor the examples. Inside a jar the defaults
 * are copied once to a temporary folder, so that every loader can read them as plain files.
 */
public final class DataFiles {

    /** The folder's name, in the working folder and on the classpath. */
    public static final String FOLDER = "data";
    /** A file every data/ holds, by which the built-in one is found on the classpath. */
    static final String MARKER = "author.json";

    /** The built-in data/, found once: null when the program has none (run from sources unbuilt). */
    private static File builtIn;
    private static boolean builtInSought;

    private DataFiles() {
    }

    /** The built-in data/ folder, or null. */
    static synchronized File builtIn() {
        if (!builtInSought) {
            builtIn = builtIn(DataFiles.class.getResource("/" + FOLDER + "/" + MARKER));
            builtInSought = true;
        }
        return builtIn;
    }

    /**
     * The file at {@code relative} in the data folder {@code data}: its own when it is there,
     * else the built-in one when that is, else its own all the same (missing: the window then
     * names it).
     */
    public static File file(File data, String relative) {
        return file(data, relative, builtIn());
    }

    static File file(File data, String relative, File builtIn) {
        File own = new File(data, relative);
        File fallback = builtIn == null ? null : new File(builtIn, relative);
        return own.exists() || fallback == null || !fallback.exists() ? own : fallback;
    }

    /**
     * The JSON files of the folder {@code relative} of {@code data} and of the built-in one, by
     * name, the data folder's own where both have a file of that name.
     */
    public static List<File> jsonFiles(File data, String relative) {
        return jsonFiles(data, relative, builtIn());
    }

    static List<File> jsonFiles(File data, String relative, File builtIn) {
        Map<String, File> byName = new TreeMap<>();
        if (builtIn != null) {
            json(new File(builtIn, relative)).forEach(f -> byName.put(f.getName(), f));
        }
        json(new File(data, relative)).forEach(f -> byName.put(f.getName(), f));
        return List.copyOf(byName.values());
    }

    private static List<File> json(File folder) {
        File[] found = folder.listFiles((dir, name) -> name.endsWith(".json"));
        return found == null ? List.of() : Arrays.stream(found).filter(File::isFile).toList();
    }

    /**
     * The file a user named: itself when it exists; else, when its path is relative and starts
     * with data/, the built-in file of the same path (so {@code java -jar} in an empty folder
     * opens {@code data/examples/...} as 'o' does); else itself, which then does not exist.
     */
    public static File named(File file) {
        return named(file, builtIn());
    }

    static File named(File file, File builtIn) {
        Path path = file.toPath().normalize();
        if (file.exists() || builtIn == null || path.isAbsolute() || path.getNameCount() < 2
                || !path.getName(0).toString().equals(FOLDER)) {
            return file;
        }
        File inside = new File(builtIn, path.subpath(1, path.getNameCount()).toString());
        return inside.exists() ? inside : file;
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
