package lagrange.mode;

/**
 * What a held mouse button holds: one thing by its index, or nothing, and the spot of it the
 * mouse took, so that the spot stays under the mouse through the drag instead of the thing's
 * centre jumping to it. A mode ends the grab when the thing goes away (hidden, deleted,
 * cleared), so a drag only ever moves something that still exists.
 */
public final class Grab {

    private int index = -1;
    private double offsetX;
    private double offsetY;

    /** Takes thing {@code index}, now at (x, y), with the mouse at (mouseX, mouseY). */
    public void take(int index, double mouseX, double mouseY, double x, double y) {
        if (index < 0) {
            throw new IllegalArgumentException("no thing to grab at index " + index);
        }
        this.index = index;
        offsetX = mouseX - x;
        offsetY = mouseY - y;
    }

    /** Lets go: a drag now moves nothing. */
    public void end() {
        index = -1;
    }

    /** Whether something is held. */
    public boolean isHeld() {
        return index >= 0;
    }

    /** The held thing's index, or -1. */
    public int index() {
        return index;
    }

    /** Where the held thing's x goes with the mouse at mouseX. */
    public double x(double mouseX) {
        return mouseX - offsetX;
    }

    /** Where the held thing's y goes with the mouse at mouseY. */
    public double y(double mouseY) {
        return mouseY - offsetY;
    }
}
