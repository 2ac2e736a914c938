package lagrange.files;

import java.util.Locale;

/**
 * The bounds a JSON text must keep before a parser is given it, checked in one pass over its
 * characters: nesting at most {@link #MAX_DEPTH} deep, texts ("...") of at most
 * {@link #MAX_TEXT} characters, arrays and objects of at most {@link #MAX_ITEMS} items, and
 * numbers or words of at most {@link #MAX_WORD} characters. A parser that recurses (as
 * Processing's does) then never runs out of stack, and nothing it builds is large. The scan
 * does not check the grammar: that is the parser's work.
 */
public final class JsonBounds {

    /** A snapshot nests 3 deep (the file, keyframes, one keyframe). */
    public static final int MAX_DEPTH = 20;
    /** A title or a name is one line. */
    public static final int MAX_TEXT = 10_000;
    /** At most 10 constraints or keyframes; a curve's points stay countable. */
    public static final int MAX_ITEMS = 1_000;
    /** -1.2345678901234567E-300 has 24 characters. */
    public static final int MAX_WORD = 100;

    private JsonBounds() {
    }

    /**
     * Checks the bounds.
     *
     * @throws ReadProblem (field "") naming the bound broken and where
     */
    public static void check(String json) throws ReadProblem {
        int[] items = new int[MAX_DEPTH + 1];
        int depth = 0;
        int word = 0;
        for (int i = 0; i < json.length(); i++) {
            char c = json.charAt(i);
            if (c == '"') {
                i = stringEnd(json, i);
                word = 0;
            } else if (c == '{' || c == '[') {
                if (++depth > MAX_DEPTH) {
                    throw new ReadProblem("", "nests deeper than " + MAX_DEPTH + " levels of [ ] and { }, the most a file"
                            + " may (at character " + i + ")");
                }
                items[depth] = 0;
                word = 0;
            } else if (c == '}' || c == ']') {
                depth = Math.max(0, depth - 1);
                word = 0;
            } else if (c == ',') {
                if (depth > 0 && ++items[depth] >= MAX_ITEMS) {
                    throw new ReadProblem("", "has an array or object of more than " + count(MAX_ITEMS)
                            + " items, the most a file may hold (at character " + i + ")");
                }
                word = 0;
            } else if (c == ':' || Character.isWhitespace(c)) {
                word = 0;
            } else {
                if (++word > MAX_WORD) {
                    throw new ReadProblem("", "has a number or word longer than " + MAX_WORD
                            + " characters (at character " + (i - MAX_WORD) + ")");
                }
            }
        }
    }

    /** The index of the quote that ends the text starting at {@code start}, or the text's end. */
    private static int stringEnd(String json, int start) throws ReadProblem {
        int i = start + 1;
        while (i < json.length() && json.charAt(i) != '"') {
            i += json.charAt(i) == '\\' ? 2 : 1;
        }
        // the characters between the quotes, counting an escape as the characters it is written with
        if (i - start - 1 > MAX_TEXT) {
            throw new ReadProblem("", "has a text longer than " + count(MAX_TEXT) + " characters, the most a file"
                    + " may hold (the text at character " + start + ")");
        }
        return i;
    }

    private static String count(int n) {
        return String.format(Locale.ROOT, "%,d", n);
    }
}
