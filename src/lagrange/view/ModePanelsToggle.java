package lagrange.view;

/**
 * 'h': whether the mode's panels (the pyramid, the weights, the keyframes, the figures) stand in
 * the column beside the stage, shown by default. A band below a squarer window's stage keeps
 * them, as the stage shrinks for them there: 'h' then says so and changes nothing, so that a
 * window made wider later does not open with them hidden unasked.
 */
final class ModePanelsToggle {

    /** What 'h' says in a window too narrow for a column beside the stage. */
    static final String NARROW_WINDOW = "h hides the mode's panels beside the drawing: this window is too narrow for them";

    private boolean hidden;

    /** Hides or shows them in a {@code wide} window; returns what to tell the user, "" when done. */
    String toggle(boolean wide) {
        if (!wide) {
            return NARROW_WINDOW;
        }
        hidden = !hidden;
        return "";
    }

    /** Whether 'h' hid them. */
    boolean hidden() {
        return hidden;
    }
}
