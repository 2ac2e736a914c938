package lagrange.mode;

import java.util.Objects;

/**
 * A short word from the sketch itself (such as where a snapshot went), shown for
 * {@link #DURATION_MILLIS} and then gone, so that an old notice never lingers into later
 * pictures. Immutable; the clock is the caller's (milliseconds since the sketch started), so a
 * test needs no window and no waiting.
 *
 * @param text what to tell the user; "" for no notice
 * @param shownAtMillis when it was first shown
 */
public record Notice(String text, long shownAtMillis) {

    /** How long a notice stays: long enough to read a line of about 60 characters twice. */
    public static final long DURATION_MILLIS = 4000;

    /** No notice. */
    public static final Notice NONE = new Notice("", 0);

    /** @throws NullPointerException if text is null */
    public Notice {
        Objects.requireNonNull(text, "text");
    }

    /** The text while it is still shown at {@code nowMillis}, else "". */
    public String textAt(long nowMillis) {
        long age = nowMillis - shownAtMillis;
        return age >= 0 && age < DURATION_MILLIS ? text : "";
    }
}
