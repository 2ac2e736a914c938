package lagrange.page;

import lagrange.files.Json;
import lagrange.files.ReadProblem;
import java.io.File;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.util.Map;

/**
 * Who hands the page in, from data/author.json: the title, the name and the optional email. A
 * missing file gives the same defaults as the window; a broken one, or a field that is not text,
 * gives those defaults and a problem that the page shows, as the window does.
 *
 * @param title the page's title and heading
 * @param name the author's name
 * @param email the author's email, "" when author.json has none
 * @param problem why author.json could not be read whole, "" when it could
 */
record PageAuthor(String title, String name, String email, String problem) {

    static final String FILE = "author.json";
    /** The window's own defaults (lagrange.sketch.Author), so that page and window agree. */
    static final String DEFAULT_TITLE = "Lagrange interpolation with Neville's algorithm";
    static final String DEFAULT_NAME = "put your name in data/" + FILE;

    /** Reads data/author.json from the folder {@code data}. */
    static PageAuthor read(File data) {
        File file = new File(data, FILE);
        if (!file.isFile()) {
            return new PageAuthor(DEFAULT_TITLE, DEFAULT_NAME, "", "");
        }
        Object tree;
        try {
            tree = Json.read(file);
        } catch (ReadProblem unreadable) {
            return new PageAuthor(DEFAULT_TITLE, DEFAULT_NAME, "",
                    "data/" + FILE + " could not be read: " + unreadable.getMessage());
        }
        if (!(tree instanceof Map<?, ?> fields)) {
            return new PageAuthor(DEFAULT_TITLE, DEFAULT_NAME, "", "data/" + FILE + " is not a JSON object {...}");
        }
        StringBuilder problems = new StringBuilder();
        String title = text(fields, "title", DEFAULT_TITLE, problems);
        String name = text(fields, "name", DEFAULT_NAME, problems);
        String email = text(fields, "email", "", problems);
        return new PageAuthor(title, name, email, problems.toString());
    }

    /** The field's text, or {@code otherwise} when it is absent or blank; a field that is not text is a problem. */
    private static String text(Map<?, ?> fields, String field, String otherwise, StringBuilder problems) {
        Object value = fields.get(field);
        if (value instanceof String text) {
            return text.isBlank() ? otherwise : text.strip();
        }
        if (value != null) {
            problems.append(problems.length() == 0 ? "data/" + FILE + ": " : "; ")
                    .append('"').append(field).append("\" is not a text in quotes");
        }
        return otherwise;
    }
}
