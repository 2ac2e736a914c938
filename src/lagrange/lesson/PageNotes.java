package lagrange.lesson;

import java.util.Map;
import lagrange.files.ReadProblem;

/**
 * What a lesson's page says beside its drawing: its {@code "title"}, its {@code "caption"} (the
 * slide's claim and what to try) and, optionally, its {@code "reveal"} (the answer a key shows).
 * A reveal may ask for what the drawing computes: {@link #WEIGHTS} becomes the Lagrange weights
 * at the plot's t*, over a common denominator, and {@link #TIME_FRACTION} the animation's
 * (t - a)/(b - a) at its current time; {@code {position at T}} ({@link PositionMark}) is put in as
 * the page is read, from the page's own keyframes: where the particle is at time T.
 */
public record PageNotes(String title, String caption, String reveal) {

    /** In a reveal: the pyramid's weights w_i(t*), as Neville.weights computes them. */
    public static final String WEIGHTS = "{weights}";
    /** In a reveal: (t - a)/(b - a) at the animation's current time t, a and b its first and last keyframes' times. */
    public static final String TIME_FRACTION = "{time fraction}";

    /**
     * The notes of a page's file, given as its plain tree.
     *
     * @throws ReadProblem naming "caption" when it is missing or not text, or "title" or "reveal" when not text
     */
    public static PageNotes read(Object tree) throws ReadProblem {
        if (!(tree instanceof Map<?, ?> file)) {
            throw new ReadProblem("", "is not a JSON object {...}");
        }
        if (!file.containsKey("caption")) {
            throw new ReadProblem("caption", "is missing: a lesson's page says what to see and try in \"caption\"");
        }
        return new PageNotes(text(file, "title"), text(file, "caption"), PositionMark.fill(text(file, "reveal"), file));
    }

    private static String text(Map<?, ?> file, String field) throws ReadProblem {
        Object value = file.get(field);
        if (value == null) {
            return "";
        }
        if (!(value instanceof String text)) {
            throw new ReadProblem(field, "must be text in quotes");
        }
        return text;
    }
}
