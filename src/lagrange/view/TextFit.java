package lagrange.view;

import java.util.ArrayList;
import java.util.List;
import lagrange.draw.Canvas;
import lagrange.draw.Face;

/**
 * Fits text into a width in the current font of a graphics: shortened with an ellipsis, or
 * wrapped at spaces (at any character where one word is wider than the line) into at most a
 * number of lines, the last one shortened if the text goes on. So no text the sketch draws ever
 * runs past its room.
 */
public final class TextFit {

    static final String ELLIPSIS = "\u2026";
    /** What a formula's line never ends with: the term after it would open the next line. */
    private static final String OPERATORS = "+-*/=<>";

    private TextFit() {
    }

    /** The text, or its longest start that fits {@code width} with an ellipsis after it. */
    public static String shorten(Canvas g, String text, float width) {
        if (g.textWidth(text) <= width) {
            return text;
        }
        int end = text.length();
        while (end > 0 && g.textWidth(text.substring(0, end).stripTrailing() + ELLIPSIS) > width) {
            end--;
        }
        return end == 0 ? "" : text.substring(0, end).stripTrailing() + ELLIPSIS;
    }

    /**
     * {@code face}, or a smaller size of it in which the whole text fits {@code width}: for a
     * text that must never lose its end, as the student's name, whose last name the lecture asks
     * for on every picture. It leaves g's font set to the face returned.
     */
    public static Face shrunk(Canvas g, Face face, String text, float width) {
        g.textFont(face);
        float measured = g.textWidth(text);
        if (measured <= width || measured <= 0) {
            return face;
        }
        // widths scale with the size; the floor and one step down absorb the rounding of glyphs
        Face smaller = new Face(face.family(), face.bold(), (float) Math.floor(face.size() * width / measured * 10) / 10);
        g.textFont(smaller);
        while (g.textWidth(text) > width && smaller.size() > 1) {
            smaller = new Face(face.family(), face.bold(), smaller.size() - 0.5f);
            g.textFont(smaller);
        }
        return smaller;
    }

    /**
     * The text in lines, line i no wider than {@code widths[i]} (the last width for the lines
     * after it), at most {@code maxLines} of them; a newline in the text starts a new line. Text
     * left over is cut with an ellipsis on the last line.
     */
    public static List<String> wrap(Canvas g, String text, int maxLines, float... widths) {
        List<String> lines = new ArrayList<>();
        String[] paragraphs = text.split("\n", -1);
        for (int p = 0; p < paragraphs.length && lines.size() < maxLines; p++) {
            String rest = paragraphs[p].strip();
            do {
                float width = widths[Math.min(lines.size(), widths.length - 1)];
                boolean lastLine = lines.size() == maxLines - 1;
                if (lastLine) {
                    boolean moreAfter = p < paragraphs.length - 1;
                    lines.add(shorten(g, rest + (moreAfter ? " " + ELLIPSIS : ""), width));
                    return lines;
                }
                int end = fittingEnd(g, rest, width);
                lines.add(rest.substring(0, end).stripTrailing());
                rest = rest.substring(end).strip();
            } while (!rest.isEmpty());
        }
        return lines;
    }

    /**
     * How much of the text fits one line: up to its last space that fits where a formula may
     * break (outside every parenthesis, and not after an operator, so that "(t - t0)" and
     * "G(t) + f(t)" stay readable), else its last space that fits, else as many characters as fit.
     */
    private static int fittingEnd(Canvas g, String text, float width) {
        if (g.textWidth(text) <= width) {
            return text.length();
        }
        int characters = 1;
        while (characters < text.length() && g.textWidth(text.substring(0, characters + 1)) <= width) {
            characters++;
        }
        int between = lastBreakBetweenTerms(text, characters);
        if (between > 0) {
            return between;
        }
        int space = text.lastIndexOf(' ', characters);
        return space > 0 ? space : characters;
    }

    /** The last space at or before {@code end} outside every parenthesis and after no operator, or -1. */
    static int lastBreakBetweenTerms(String text, int end) {
        int depth = 0;
        int last = -1;
        for (int i = 0; i <= Math.min(end, text.length() - 1); i++) {
            char c = text.charAt(i);
            if (c == '(' || c == '[') {
                depth++;
            } else if ((c == ')' || c == ']') && depth > 0) {
                depth--;
            } else if (c == ' ' && i > 0 && depth == 0 && OPERATORS.indexOf(text.charAt(i - 1)) < 0) {
                last = i;
            }
        }
        return last;
    }
}
