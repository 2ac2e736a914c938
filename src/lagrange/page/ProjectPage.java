package lagrange.page;

import java.io.File;
import java.io.IOException;
import java.io.OutputStream;
import java.io.PrintStream;
import java.net.URL;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.nio.file.StandardOpenOption;
import java.util.Arrays;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import lagrange.files.DataFiles;

/**
 * The lecture's Personal Project Page, written by the sketch: pictures/index.html with the title,
 * name, face and email of data/author.json and data/pic.jpg, every snapshot in pictures/ with a
 * caption from its JSON, sorted into the lecture's parts, a zip of the source and its printable
 * listing, the jar when it lies beside the page, and the typed explanation of
 * data/explanation.md. A static page that needs nothing outside its folder. What is still the
 * shipped placeholder (author.json, pic.jpg) is said, and the page written all the same.
 *
 * <p>It never touches a snapshot. It replaces only the four files it writes (index.html, the
 * face's copy, source.zip, source.html), and only when it wrote them before: a file of that name
 * that it did not write stops it before anything is written.
 */
public final class ProjectPage {

    /** The sketch's command-line argument that writes the page and ends, with no window. */
    public static final String ARGUMENT = "--page";
    static final String PAGE = "index.html";
    static final String FACE = "face.jpg";
    static final String SOURCES = "source.zip";
    static final String LISTING = "source.html";
    static final String JAR = "lagrange-neville.jar";
    static final String EXPLANATION = "explanation.md";
    static final String PICTURE = "pic.jpg";

    /**
     * What writing the page did.
     *
     * @param written whether the page was written
     * @param message what to tell the user: where the page went, or why it was not written
     */
    public record Result(boolean written, String message) {
    }

    private ProjectPage() {
    }

    /**
     * Writes {@code working}/pictures/index.html from {@code working}'s data/ (else the program's
     * own, as the sketch reads it) and the program's sources.
     */
    public static Result write(File working) {
        return write(DataFiles.folder(working), new File(working, "pictures"),
                ProjectPage.class.getResource(SourceArchive.MARKER), working, ProjectPage.class.getResource("/" + AppletCopy.PAGE));
    }

    /** {@link #write(File)}, and what it did said on {@code console} too ('w' in the window). */
    public static Result write(File working, PrintStream console) {
        Result result = write(working);
        console.println(result.message());
        return result;
    }

    /**
     * {@link #ARGUMENT}: writes the page for {@code working}, says what it did on {@code out}
     * (or {@code err} when it could not), and returns the exit status, 0 when written.
     */
    public static int commandLine(File working, PrintStream out, PrintStream err) {
        Result result = write(working);
        (result.written() ? out : err).println(result.message());
        return result.written() ? 0 : 1;
    }

    /** Writes the page into {@code pictures}; {@code sourceMarker} finds the program's own sources. */
    static Result write(File data, File pictures, URL sourceMarker, File working) {
        return write(data, pictures, sourceMarker, working, null);
    }

    /** The same, and {@code appletMarker} (index.html of the jar's applet/, or null) finds its web build when {@code working} has none. */
    static Result write(File data, File pictures, URL sourceMarker, File working, URL appletMarker) {
        if (!pictures.isDirectory() && !pictures.mkdirs()) {
            return refused(pictures + " cannot be made");
        }
        File picture = new File(data, PICTURE);
        try {
            String foreign = foreignFile(pictures, picture);
            if (!foreign.isEmpty()) {
                return refused(pictures.getName() + "/" + foreign
                        + " is not one the sketch wrote: move it away and write the page again");
            }
            int sourceFiles = replace(pictures, SOURCES, zip -> SourceArchive.write(sourceMarker, working, zip));
            PageAuthor author = PageAuthor.read(data);
            int listed = replace(pictures, LISTING, listing -> SourceArchive.read(sourceMarker, working,
                    root -> SourceListing.write(root, author, listing)));
            List<String> placeholders = Placeholders.of(author, picture);
            ImageSize face = ImageSize.of(picture);
            if (face != null) {
                replace(pictures, FACE, copy -> (int) Files.copy(picture.toPath(), copy));
            }
            File explanation = new File(data, EXPLANATION);
            List<SnapshotList.Entry> snapshots = SnapshotList.of(pictures);
            boolean applet = AppletCopy.write(working, data, pictures, appletMarker);
            Map<String, String> live = new HashMap<>();
            for (SnapshotList.Entry snapshot : applet ? snapshots : List.<SnapshotList.Entry>of()) {
                if (!snapshot.json().isEmpty()) {
                    live.put(snapshot.name(), AppletCopy.live(new File(pictures, snapshot.json())));
                }
            }
            String html = PageHtml.html(new PageHtml.Content(author, face, faceProblem(face, picture), placeholders,
                    snapshots, sourceFiles, listed > 0, new File(pictures, JAR).isFile(),
                    explanation.isFile() ? lenient(explanation) : null, applet, live));
            replace(pictures, PAGE, out -> {
                out.write(html.getBytes(StandardCharsets.UTF_8));
                return 1;
            });
            return new Result(true, "wrote " + pictures.getName() + "/" + PAGE + " with " + snapshots.size()
                    + (snapshots.size() == 1 ? " snapshot" : " snapshots") + ": open it in a browser"
                    + (placeholders.isEmpty() ? "" : "; but " + String.join(", and ", placeholders)));
        } catch (IOException | RuntimeException failed) {
            return refused("a file in " + pictures + " could not be written or read (" + failed + ")");
        }
    }

    /**
     * The first of the page's own file names that {@code pictures} holds a file of that the page
     * did not write, "" when there is none. The face's copy is the page's when the page is, or
     * when it is the very picture (the page deleted since).
     */
    private static String foreignFile(File pictures, File picture) throws IOException {
        File page = new File(pictures, PAGE);
        boolean ownPage = isOurPage(page);
        File face = new File(pictures, FACE);
        File sources = new File(pictures, SOURCES);
        File listing = new File(pictures, LISTING);
        if (page.exists() && !ownPage) {
            return PAGE;
        }
        if (face.exists() && !(face.isFile() && (ownPage || sameBytes(face, picture)))) {
            return FACE;
        }
        if (sources.exists() && !(sources.isFile() && SourceArchive.isOurs(sources))) {
            return SOURCES;
        }
        return listing.exists() && !SourceListing.isOurs(listing) ? LISTING : "";
    }

    private static String faceProblem(ImageSize face, File picture) {
        return face != null ? ""
                : picture.isFile() ? "data/" + PICTURE + " is not a picture a browser shows (JPEG, PNG or GIF)"
                : "no face picture: put one in data/" + PICTURE + " and write this page again";
    }

    private static Result refused(String why) {
        return new Result(false, "cannot write the page: " + why);
    }

    /** True when {@code page} is an index.html this class wrote (it bears {@link PageHtml#GENERATOR}). */
    private static boolean isOurPage(File page) throws IOException {
        return page.isFile() && lenient(page).contains(PageHtml.GENERATOR);
    }

    /**
     * The file's text as UTF-8, each byte that is no UTF-8 read as U+FFFD: an explanation saved
     * in another encoding still shows, and a page of the student's own in one is simply not ours.
     */
    private static String lenient(File file) throws IOException {
        return new String(Files.readAllBytes(file.toPath()), StandardCharsets.UTF_8);
    }

    private static boolean sameBytes(File a, File b) throws IOException {
        return b.isFile() && Arrays.equals(Files.readAllBytes(a.toPath()), Files.readAllBytes(b.toPath()));
    }

    /** What fills a new file; returns how much it wrote, 0 for nothing worth keeping. */
    private interface Filling {
        int fill(OutputStream out) throws IOException;
    }

    /**
     * Fills a new temporary file beside {@code name} and then puts it in place of {@code name} in
     * one move, so that a failure halfway leaves the old file whole; a filling that wrote nothing
     * (0) leaves the old file as it was.
     *
     * @return what the filling returned
     */
    private static int replace(File folder, String name, Filling filling) throws IOException {
        // a new name of its own, made with the folder's usual permissions, which a web server reads
        Path temporary = folder.toPath().resolve("." + name + "-" + ProcessHandle.current().pid() + "-"
                + System.nanoTime());
        try {
            int written;
            try (OutputStream out = Files.newOutputStream(temporary, StandardOpenOption.CREATE_NEW)) {
                written = filling.fill(out);
            }
            if (written > 0) {
                Files.move(temporary, folder.toPath().resolve(name),
                        StandardCopyOption.REPLACE_EXISTING, StandardCopyOption.ATOMIC_MOVE);
            }
            return written;
        } finally {
            Files.deleteIfExists(temporary);
        }
    }
}
