package lagrange.mode;

import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * Names for snapshots, P000, P001, ...: the next number is one past the highest already among
 * the folder's files, so a snap never overwrites an earlier one, also across runs and modes.
 */
public final class PictureNumbering {

    private static final Pattern SNAPSHOT = Pattern.compile("P(\\d+)\\.(jpg|json)");

    private PictureNumbering() {
    }

    /** The number after the highest of names like P007.jpg or P007.json; 0 if there is none. */
    public static int next(String[] fileNames) {
        int next = 0;
        for (String name : fileNames) {
            Matcher m = SNAPSHOT.matcher(name);
            if (m.matches() && m.group(1).length() <= 9) {
                next = Math.max(next, Integer.parseInt(m.group(1)) + 1);
            }
        }
        return next;
    }

    /** The base name of snapshot {@code number}, at least three digits: P000, P042, P1234. */
    public static String baseName(int number) {
        if (number < 0) {
            throw new IllegalArgumentException("snapshot number " + number + " is negative");
        }
        return String.format(java.util.Locale.ROOT, "P%03d", number);
    }
}
