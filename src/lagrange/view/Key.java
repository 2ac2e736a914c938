package lagrange.view;

/**
 * A key as Processing gives it to the desktop's shell: {@code key}, the character typed (or
 * {@link #CODED} for a key with none), and {@code keyCode}, the key's code (Processing's and
 * AWT's values: 37 to 40 the arrows, 33 and 34 PAGE UP and PAGE DOWN). The page makes it from
 * the browser's {@code KeyboardEvent.key}, so that every key does in the page what it does in
 * the window, where one {@link Session} takes them all.
 *
 * @param key the character, or CODED
 * @param keyCode the key's code
 */
public record Key(char key, int keyCode) {

    /** Processing's {@code CODED}: the key has no character, read its code. */
    public static final char CODED = 0xFFFF;
    public static final char TAB = '\t';
    public static final char ENTER = '\n';
    /** What some keyboards' ENTER gives on a desktop (Processing's RETURN). */
    public static final char RETURN = '\r';
    public static final char BACKSPACE = '\b';
    public static final char DELETE = 127;
    public static final int LEFT = 37;
    public static final int UP = 38;
    public static final int RIGHT = 39;
    public static final int DOWN = 40;
    public static final int PAGE_UP = 33;
    public static final int PAGE_DOWN = 34;

    /**
     * The key of a browser's {@code KeyboardEvent} ({@code key} as it names it: "a", "A", "Tab",
     * "ArrowUp"), or null for one the sketch has no use for (a modifier alone, a function key)
     * and for any key pressed with Ctrl, Alt or Meta, which stays the browser's (copy, reload).
     */
    public static Key fromBrowser(String name, boolean withCommand) {
        if (withCommand || name == null || name.isEmpty()) {
            return null;
        }
        if (name.length() == 1) {
            char c = name.charAt(0);
            return new Key(c, Character.toUpperCase(c));
        }
        return switch (name) {
            case "Tab" -> new Key(TAB, 9);
            case "Enter" -> new Key(ENTER, 10);
            case "Backspace" -> new Key(BACKSPACE, 8);
            case "Delete" -> new Key(DELETE, 127);
            case "ArrowLeft" -> new Key(CODED, LEFT);
            case "ArrowUp" -> new Key(CODED, UP);
            case "ArrowRight" -> new Key(CODED, RIGHT);
            case "ArrowDown" -> new Key(CODED, DOWN);
            case "PageUp" -> new Key(CODED, PAGE_UP);
            case "PageDown" -> new Key(CODED, PAGE_DOWN);
            default -> null;
        };
    }

    /** The key that types {@code c}, as {@link #fromBrowser} gives it for a one-character name. */
    public static Key typed(char c) {
        return fromBrowser(String.valueOf(c), false);
    }

    /** An arrow or PAGE key, which types no character. */
    public static Key coded(int keyCode) {
        return new Key(CODED, keyCode);
    }
}
