package lagrange.page;

import java.io.File;
import java.io.IOException;
import java.io.OutputStream;
import java.net.URI;
import java.net.URISyntaxException;
import java.net.URL;
import java.nio.file.FileSystem;
import java.nio.file.FileSystemAlreadyExistsException;
import java.nio.file.FileSystems;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.stream.Stream;
import java.util.zip.ZipEntry;
import java.util.zip.ZipFile;
import java.util.zip.ZipOutputStream;

/**
 * The program's source as a zip of src/ for the page to link. Run from the jar, the sources are
 * the ones packed in it (the build copies src/ to the jar's source/), so that the page always
 * holds the source of the program that wrote it; run from a project folder, its src/.
 */
final class SourceArchive {

    /** Where the build puts src/ on the classpath. */
    static final String FOLDER = "source";
    /** A file every source/ holds, by which it is found on the classpath. */
    static final String MARKER = "/" + FOLDER + "/lagrange/page/ProjectPage.java";
    /** The zip's comment, by which the page knows a source.zip as its own, to replace. */
    static final String COMMENT = "src/ of the Lagrange-Neville sketch, written for its project page";

    private SourceArchive() {
    }

    /**
     * Writes the zip of the sources into {@code zip}: those in the jar that holds
     * {@code marker} when it is a jar's; else {@code working}/src.
     *
     * @return how many files it holds, 0 when no sources were found (and nothing was written)
     */
    static int write(URL marker, File working, OutputStream zip) throws IOException {
        return read(marker, working, root -> root == null ? 0 : write(root, zip));
    }

    /** What is done with the sources' root folder (null when there are none). */
    interface Reading<T> {
        T read(Path root) throws IOException;
    }

    /**
     * Hands the root of the program's sources to {@code reading}: the jar's source/ when
     * {@code marker} lies in a jar, else {@code working}/src, or null when neither is there. The
     * zip and the printable listing read the very same files this way.
     */
    static <T> T read(URL marker, File working, Reading<T> reading) throws IOException {
        URI jar = jarOf(marker);
        if (jar != null) {
            try (FileSystem files = FileSystems.newFileSystem(jar, Map.of())) {
                return reading.read(files.getPath("/" + FOLDER));
            } catch (FileSystemAlreadyExistsException open) {
                // opened by another part of the program (and closed by it): read it, leave it open
                return reading.read(FileSystems.getFileSystem(jar).getPath("/" + FOLDER));
            }
        }
        File src = new File(working, "src");
        return reading.read(src.isDirectory() ? src.toPath().toRealPath() : null);
    }

    /** The marker's URI when it lies in a jar; null when it is a plain file or there is none. */
    private static URI jarOf(URL marker) throws IOException {
        try {
            return marker != null && "jar".equals(marker.toURI().getScheme()) ? marker.toURI() : null;
        } catch (URISyntaxException malformed) {
            throw new IOException("the program's own location cannot be read: " + marker, malformed);
        }
    }

    /** Writes every file under {@code root} as src/..., in path order, and returns how many. */
    private static int write(Path root, OutputStream zip) throws IOException {
        List<Path> files;
        try (Stream<Path> walk = Files.walk(root)) {
            files = walk.filter(Files::isRegularFile).sorted().toList();
        }
        if (files.isEmpty()) {
            return 0;
        }
        try (ZipOutputStream out = new ZipOutputStream(zip)) {
            out.setComment(COMMENT);
            for (Path file : files) {
                ZipEntry entry = new ZipEntry("src/" + root.relativize(file).toString().replace('\\', '/'));
                // the file's own time, not the zip's: the same sources make the same zip, and unzipped
                // they bear the times they were written at
                entry.setLastModifiedTime(Files.getLastModifiedTime(file));
                out.putNextEntry(entry);
                Files.copy(file, out); // the next entry, or the end of the zip, closes this one
            }
        }
        return files.size();
    }

    /** True when {@code file} is a zip that this class wrote (it bears {@link #COMMENT}). */
    static boolean isOurs(File file) {
        try (ZipFile zip = new ZipFile(file)) {
            return COMMENT.equals(zip.getComment());
        } catch (IOException notAZip) {
            return false;
        }
    }
}
