package lagrange.web;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import lagrange.files.JsonObject;
import lagrange.mode.Words;

/**
 * What the canvas shows, in words, for a screen reader (its {@code aria-label}): the mode, its
 * status line, and the points it is drawn from, in stage units, from the snapshot of what is
 * shown: the plot's constraints (t, y), the curve's points, the animation's keyframes at their
 * times. The samples mode names its function and nodes in its status already.
 */
public final class TextAlternative {

    /** More points than this are counted, not listed: a label is read aloud whole. */
    static final int MOST_LISTED = 10;

    private TextAlternative() {
    }

    public static String of(String mode, String status, JsonObject snapshot) {
        StringBuilder text = new StringBuilder(mode);
        if (!status.isEmpty()) {
            text.append(": ").append(status.replace('\n', ' '));
        }
        List<String> points = new ArrayList<>();
        String noun = "";
        if (snapshot.get("constraints") instanceof List<?> constraints) {
            noun = "constraint";
            constraints.forEach(c -> points.add(point(c, "t", "y")));
        } else if (snapshot.get("points") instanceof List<?> clicked) {
            noun = "point";
            clicked.forEach(p -> points.add(point(p, "x", "y")));
        } else if (snapshot.get("keyframes") instanceof List<?> keyframes) {
            noun = "keyframe";
            keyframes.forEach(k -> points.add(point(k, "x", "y") + " at " + number(k, "time") + " s"));
        }
        if (!noun.isEmpty()) {
            text.append(". ").append(Words.count(points.size(), noun));
            if (!points.isEmpty() && points.size() <= MOST_LISTED) {
                text.append(": ").append(String.join(", ", points));
            }
        }
        return text.append('.').toString();
    }

    private static String point(Object item, String x, String y) {
        return "(" + number(item, x) + ", " + number(item, y) + ")";
    }

    private static String number(Object item, String field) {
        if (item instanceof Map<?, ?> fields && fields.get(field) instanceof Number number) {
            // to a tenth of a unit: a label is heard, and a dragged point sits between pixels
            return Words.number(Math.round(number.doubleValue() * 10) / 10.0);
        }
        return "?";
    }
}
