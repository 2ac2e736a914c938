package lagrange.curve;

/**
 * The lecture's "lack of local control", made visible: a copy of one curve as it was when a
 * point was pressed, and which of its samples have moved since. A subdivision curve moves only
 * near the dragged point; the global polynomial moves everywhere.
 */
final class MovedParts {

    /**
     * A sample counts as moved when it is this many pixels from where it was at the press: far
     * below what an eye sees, far above round-off, so that what is lit has truly moved.
     */
    static final double MOVED = 1.0 / 100;

    private double[][] atPress = new double[0][];
    private boolean[] moved = new boolean[0];
    private boolean holding;
    /** Whether the curve compared last had another number of samples than at the press. */
    private boolean allMoved;
    private int presses;

    /** Keeps a copy of {@code curve} as it is at the press, in arrays reused from press to press. */
    void press(double[][] curve) {
        if (atPress.length != curve.length) {
            atPress = new double[curve.length][2];
            moved = new boolean[curve.length];
        }
        for (int k = 0; k < curve.length; k++) {
            atPress[k][0] = curve[k][0];
            atPress[k][1] = curve[k][1];
            moved[k] = false;
        }
        allMoved = false;
        holding = true;
        presses++;
    }

    /** The drag ended: nothing is compared any more. */
    void release() {
        holding = false;
    }

    /** Whether a press's copy is held, so that {@link #moved} means something. */
    boolean holding() {
        return holding;
    }

    /**
     * Marks which samples of {@code curve}, the same curve after an edit, moved since the press.
     * When a merge changed the number of samples, no sample matches one at the press: all moved.
     */
    void compare(double[][] curve) {
        allMoved = curve.length != atPress.length;
        if (allMoved) {
            return;
        }
        // squared, without Math.hypot: a drag compares every sample of every curve each frame;
        // a square that overflows is infinite, still beyond MOVED, and one that underflows is 0
        for (int k = 0; k < curve.length; k++) {
            double dx = curve[k][0] - atPress[k][0];
            double dy = curve[k][1] - atPress[k][1];
            moved[k] = dx * dx + dy * dy > MOVED * MOVED;
        }
    }

    /** Whether sample k moved since the press, as of the last {@link #compare}. */
    boolean moved(int k) {
        return holding && (allMoved || moved[k]);
    }

    /** The curve as it was at the last press, in arrays reused by the next press. */
    double[][] atPress() {
        return atPress;
    }

    /** Counts the presses, so that a view redoes its work on the press-time curve only after one. */
    int presses() {
        return presses;
    }
}
