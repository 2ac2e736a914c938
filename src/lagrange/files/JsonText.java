package lagrange.files;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * A small JSON reader for the page, which must run without Processing (its JSON classes are the
 * sketch's): the text as the plain tree {@link lagrange.files.SnapshotReader} also reads, objects
 * as {@link Map}, arrays as {@link List}, numbers as {@link Double}, and texts, booleans and null
 * as they are. It reads RFC 8259 JSON; a leading byte order mark is skipped.
 */
final class JsonText {

    /** Deeper nesting than any snapshot has; it keeps a hostile file from overflowing the stack. */
    static final int MAX_DEPTH = 100;

    private final String text;
    private int at;

    private JsonText(String text) {
        this.text = text;
    }

    /**
     * The tree of one JSON value, O(length of the text).
     *
     * @throws IllegalArgumentException naming the character where the text stops being JSON
     */
    static Object parse(String text) {
        JsonText reader = new JsonText(text.startsWith("\uFEFF") ? text.substring(1) : text);
        Object value = reader.value(0);
        reader.skipSpace();
        if (reader.at < reader.text.length()) {
            throw reader.problem("text after the JSON value");
        }
        return value;
    }

    private Object value(int depth) {
        if (depth > MAX_DEPTH) {
            throw problem("nesting deeper than " + MAX_DEPTH);
        }
        skipSpace();
        char c = peek();
        return switch (c) {
            case '{' -> object(depth);
            case '[' -> array(depth);
            case '"' -> string();
            case 't' -> word("true", Boolean.TRUE);
            case 'f' -> word("false", Boolean.FALSE);
            case 'n' -> word("null", null);
            default -> number();
        };
    }

    private Map<String, Object> object(int depth) {
        Map<String, Object> object = new LinkedHashMap<>();
        at++;
        if (!nextIs('}')) {
            do {
                skipSpace();
                if (peek() != '"') {
                    throw problem("a name in quotes expected");
                }
                String name = string();
                expect(':');
                object.put(name, value(depth + 1));
            } while (nextIs(','));
            expect('}');
        }
        return object;
    }

    private List<Object> array(int depth) {
        List<Object> array = new ArrayList<>();
        at++;
        if (!nextIs(']')) {
            do {
                array.add(value(depth + 1));
            } while (nextIs(','));
            expect(']');
        }
        return array;
    }

    private String string() {
        StringBuilder out = new StringBuilder();
        at++;
        for (char c = next(); c != '"'; c = next()) {
            if (c < ' ') {
                at--; // the problem is the character just read
                throw problem("a control character in a string");
            }
            out.append(c == '\\' ? escaped(next()) : c);
        }
        return out.toString();
    }

    private char escaped(char c) {
        return switch (c) {
            case '"', '\\', '/' -> c;
            case 'b' -> '\b';
            case 'f' -> '\f';
            case 'n' -> '\n';
            case 'r' -> '\r';
            case 't' -> '\t';
            case 'u' -> unicode();
            default -> {
                at--;
                throw problem(printable(c) ? "an unknown escape \\" + c : "an unknown escape: \\ before " + shown(c));
            }
        };
    }

    private char unicode() {
        String hex = text.substring(at, Math.min(at + 4, text.length()));
        if (!hex.matches("[0-9a-fA-F]{4}")) {
            throw problem("four hex digits expected after \\u, not "
                    + (hex.chars().allMatch(c -> printable((char) c)) ? "\"" + hex + "\"" : shown(hex)));
        }
        at += 4;
        return (char) Integer.parseInt(hex, 16);
    }

    private Object word(String word, Object value) {
        if (!text.startsWith(word, at)) {
            throw problem("a value expected");
        }
        at += word.length();
        return value;
    }

    private Double number() {
        int start = at;
        while (at < text.length() && "+-0123456789.eE".indexOf(text.charAt(at)) >= 0) {
            at++;
        }
        String number = text.substring(start, at);
        if (!number.matches("-?(0|[1-9]\\d*)(\\.\\d+)?([eE][+-]?\\d+)?")) {
            at = start;
            throw problem("a value expected");
        }
        return Double.valueOf(number);
    }

    private void skipSpace() {
        while (at < text.length() && " \t\r\n".indexOf(text.charAt(at)) >= 0) {
            at++;
        }
    }

    /** Skips space; true (and takes it) if the next character is c. */
    private boolean nextIs(char c) {
        skipSpace();
        if (at < text.length() && text.charAt(at) == c) {
            at++;
            return true;
        }
        return false;
    }

    private void expect(char c) {
        if (!nextIs(c)) {
            throw problem("'" + c + "' expected");
        }
    }

    private char peek() {
        if (at >= text.length()) {
            throw problem("the text ends too soon");
        }
        return text.charAt(at);
    }

    private char next() {
        char c = peek();
        at++;
        return c;
    }

    /** True for a character a message can show as itself: printable ASCII. */
    static boolean printable(char c) {
        return c >= ' ' && c < 127;
    }

    /** A character as a message names it: 'q' when printable, else its code point, U+000D. */
    static String shown(char c) {
        return printable(c) ? "'" + c + "'" : "U+" + Integer.toHexString(0x10000 | c).substring(1).toUpperCase();
    }

    /** Characters as a message names them, one by one: 'a' U+000D. */
    private static String shown(String text) {
        StringBuilder out = new StringBuilder();
        for (char c : text.toCharArray()) {
            out.append(out.length() == 0 ? "" : " ").append(shown(c));
        }
        return out.toString();
    }

    private IllegalArgumentException problem(String what) {
        return new IllegalArgumentException("at character " + (at + 1) + ": " + what);
    }
}
