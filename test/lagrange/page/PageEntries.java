package lagrange.page;

import java.io.File;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

/**
 * The page's readers as the fuzz targets (lagrange.fuzz) call them: the same package-private
 * entries the page itself uses, made reachable from outside the package for tests only, so that
 * the program's API stays as small as it is.
 */
public final class PageEntries {

    /** One scratch data/ folder a test JVM, into which each author.json is written in turn. */
    private static Path data;

    private PageEntries() {
    }

    /** data/explanation.md's text as the page's HTML (Explanation). */
    public static String explanationHtml(String markdown) {
        return Explanation.html(markdown);
    }

    /**
     * Who the page shows for an author.json of these bytes: the title, the name, the email and
     * the problem, as PageAuthor reads them from a data/ folder.
     */
    public static List<String> author(byte[] authorJson) {
        PageAuthor author = PageAuthor.read(withAuthor(authorJson));
        return List.of(author.title(), author.name(), author.email(), author.problem());
    }

    /** The whole page for this author, with no face, snapshot, source or explanation. */
    public static String pageOf(String title, String name, String email, String problem) {
        return PageHtml.html(new PageHtml.Content(new PageAuthor(title, name, email, problem), null, "", List.of(),
                List.of(), 0, false, false, null, false, java.util.Map.of()));
    }

    /** The page's defaults, which an author.json that gives none leaves: title, name. */
    public static List<String> defaults() {
        return List.of(PageAuthor.DEFAULT_TITLE, PageAuthor.DEFAULT_NAME);
    }

    private static synchronized File withAuthor(byte[] authorJson) {
        try {
            if (data == null) {
                data = Files.createTempDirectory("fuzz-data");
                data.toFile().deleteOnExit();
                data.resolve(PageAuthor.FILE).toFile().deleteOnExit();
            }
            Files.write(data.resolve(PageAuthor.FILE), authorJson);
            return data.toFile();
        } catch (IOException cannotWrite) {
            throw new UncheckedIOException(cannotWrite);
        }
    }
}
