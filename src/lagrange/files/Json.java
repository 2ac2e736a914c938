package lagrange.files;

import java.io.File;
import java.util.List;
import java.util.Map;
import lagrange.mode.Words;

/**
 * The program's one JSON reader and writer, in pure Java, for every surface: a text becomes the
 * plain tree {@link SnapshotReader} reads (objects as {@link Map} in their order, arrays as
 * {@link List}, every number a {@link Double}, texts, booleans and null as they are), and a
 * tree becomes text again. Every text is held to {@link JsonBounds} before it is parsed.
 */
public final class Json {

    private Json() {
    }

    /**
     * The tree of a JSON file: snapshots, examples, lesson pages, author.json. The bytes are
     * checked by {@link FileText}, the text by {@link #parse}.
     *
     * @throws ReadProblem (field "") naming the bound the file broke, or why it is not JSON
     */
    public static Object read(File file) throws ReadProblem {
        return parse(FileText.read(file));
    }

    /**
     * The tree of a JSON text of any origin (a file's, a link's), O(its length): checked
     * against {@link JsonBounds} first, so that no text can exhaust the stack or the memory.
     *
     * @throws ReadProblem (field "") naming the bound the text broke, or the character where it
     *     stops being JSON ("is not valid JSON at character 12: ',' expected")
     */
    public static Object parse(String text) throws ReadProblem {
        JsonBounds.check(text);
        try {
            return JsonText.parse(text);
        } catch (IllegalArgumentException invalid) {
            throw new ReadProblem("", "is not valid JSON " + invalid.getMessage());
        }
    }

    /**
     * The tree as JSON text, indented by two spaces a level, as the snapshots have always been
     * written: a whole number without ".0" (300, not 300.0), others as {@link Double#toString}.
     *
     * @throws IllegalArgumentException for a number that is not finite, or a value that is no
     *     JSON (not a map, list, text, number, boolean, {@link JsonObject} or null)
     */
    public static String write(Object tree) {
        StringBuilder out = new StringBuilder();
        write(tree, out, "");
        return out.toString();
    }

    private static void write(Object value, StringBuilder out, String indent) {
        String inner = indent + "  ";
        if (value instanceof JsonObject object) {
            write(object.tree(), out, indent);
        } else if (value instanceof Map<?, ?> map) {
            if (map.isEmpty()) {
                out.append("{}");
                return;
            }
            out.append("{");
            String comma = "\n";
            for (Map.Entry<?, ?> entry : map.entrySet()) {
                out.append(comma).append(inner);
                quote(String.valueOf(entry.getKey()), out);
                out.append(": ");
                write(entry.getValue(), out, inner);
                comma = ",\n";
            }
            out.append("\n").append(indent).append("}");
        } else if (value instanceof List<?> list) {
            if (list.isEmpty()) {
                out.append("[]");
                return;
            }
            out.append("[");
            String comma = "\n";
            for (Object item : list) {
                out.append(comma).append(inner);
                write(item, out, inner);
                comma = ",\n";
            }
            out.append("\n").append(indent).append("]");
        } else if (value instanceof String text) {
            quote(text, out);
        } else if (value instanceof Number number) {
            out.append(number(number.doubleValue()));
        } else if (value instanceof Boolean || value == null) {
            out.append(value);
        } else {
            throw new IllegalArgumentException("no JSON value: " + value.getClass().getSimpleName());
        }
    }

    /** A finite number as JSON writes it: 300 for 300.0, 0.1 for 0.1, 1.0E308 as Java writes it. */
    static String number(double value) {
        if (!Double.isFinite(value)) {
            throw new IllegalArgumentException("JSON has no number " + value);
        }
        String text = Double.toString(value);
        if (text.endsWith(".0")) {
            return text.substring(0, text.length() - 2);
        }
        return text;
    }

    private static void quote(String text, StringBuilder out) {
        out.append('"');
        for (int i = 0; i < text.length(); i++) {
            char c = text.charAt(i);
            switch (c) {
                case '"' -> out.append("\\\"");
                case '\\' -> out.append("\\\\");
                case '\n' -> out.append("\\n");
                case '\r' -> out.append("\\r");
                case '\t' -> out.append("\\t");
                default -> {
                    if (c < ' ' || c == '\u2028' || c == '\u2029') {
                        out.append(String.format("\\u%04x", (int) c));
                    } else {
                        out.append(c);
                    }
                }
            }
        }
        out.append('"');
    }

    /** What a value of the tree is, in words: "an array", "an object", "the number 3.0", "true". */
    public static String kind(Object value) {
        if (value instanceof List) {
            return "an array";
        }
        if (value instanceof Map) {
            return "an object";
        }
        return value instanceof Double number ? "the number " + Words.number(number) : String.valueOf(value);
    }
}
