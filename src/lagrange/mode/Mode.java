package lagrange.mode;

/**
 * One mode of the sketch, as the window's event handlers see it: plain numbers in (window
 * pixels, y down), state out through each mode's own getters. A mode never reads the mouse or
 * the window itself, so a test can drive it with a sequence of events.
 */
public interface Mode {

    /** The mode's name, shown in the window and written into snapshots. */
    String name();

    /** Every key and mouse action of this mode, in at most two lines split by a newline. */
    String help();

    /** The mouse button went down at (x, y). */
    void press(double x, double y);

    /** The mouse moved to (x, y) with the button down. */
    void drag(double x, double y);

    /** The mouse button went up. */
    default void release() {
    }

    /** A key was typed while the mouse was at (mouseX, mouseY). Unknown keys are ignored. */
    void key(char key, double mouseX, double mouseY);

    /** The four arrow keys, which the window reports apart from typed characters. */
    enum Arrow { LEFT, RIGHT, UP, DOWN }

    /** An arrow key was pressed; only modes that step something use it. */
    default void arrow(Arrow arrow) {
    }

    /** The mouse moved to (x, y) with no button down; only modes that follow the pointer use it. */
    default void hover(double x, double y) {
    }

    /** Time went on by {@code seconds} (once a frame); only modes that play something use it. */
    default void advance(double seconds) {
    }

    /** What the window should tell the user now (a refused edit, a missing curve), or "". */
    String message();
}
