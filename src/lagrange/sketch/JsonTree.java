package lagrange.sketch;

import java.io.File;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.function.Function;
import lagrange.files.FileText;
import lagrange.files.JsonBounds;
import lagrange.files.ReadProblem;
import lagrange.mode.Words;
import processing.data.JSONArray;
import processing.data.JSONObject;

/**
 * Processing's JSON as the plain tree {@link lagrange.files.SnapshotReader} reads, so that the
 * reader never sees Processing: objects as {@link Map}, arrays as {@link List}, every number as
 * a {@link Double}, null as null; texts and booleans as they are.
 */
public final class JsonTree {

    private JsonTree() {
    }

    /**
     * The tree of a JSON file: the one place where the sketch reads files (snapshots, examples,
     * author.json). The text is checked by {@link FileText} and {@link JsonBounds} before the
     * parser sees it, and whatever the parser throws, an Error such as a StackOverflowError
     * included, becomes a refusal, so that no file can stop the window's thread.
     *
     * @throws ReadProblem (field "") naming the bound the file broke, or why it is not JSON
     */
    static Object read(File file) throws ReadProblem {
        return read(file, JsonTree::parse);
    }

    /** {@link #read(File)} with a given parser (tests give one that throws). */
    static Object read(File file, Function<String, Object> parser) throws ReadProblem {
        String text = FileText.read(file);
        JsonBounds.check(text);
        try {
            return parser.apply(text);
        } catch (RuntimeException | StackOverflowError | OutOfMemoryError invalid) {
            throw new ReadProblem("", "is not valid JSON: " + reason(invalid));
        }
    }

    private static String reason(Throwable invalid) {
        String message = invalid.getMessage();
        return message == null || message.isBlank() ? invalid.getClass().getSimpleName() : message.strip();
    }

    /** The tree of a JSON text. @throws RuntimeException (Processing's) if it is not a JSON object */
    public static Object parse(String text) {
        return of(JSONObject.parse(text));
    }

    /** What a value of the tree is, in words: "an array", "an object", "the number 3.0", "true". */
    static String kind(Object value) {
        if (value instanceof List) {
            return "an array";
        }
        if (value instanceof Map) {
            return "an object";
        }
        return value instanceof Double number ? "the number " + Words.number(number) : String.valueOf(value);
    }

    static Object of(Object json) {
        if (json instanceof JSONObject object) {
            Map<String, Object> map = new LinkedHashMap<>();
            for (Object key : object.keys()) {
                map.put((String) key, of(object.get((String) key)));
            }
            return map;
        }
        if (json instanceof JSONArray array) {
            List<Object> list = new ArrayList<>();
            for (int i = 0; i < array.size(); i++) {
                list.add(of(array.get(i)));
            }
            return list;
        }
        if (json instanceof Number number) {
            return number.doubleValue();
        }
        return JSONObject.NULL.equals(json) ? null : json;
    }
}
