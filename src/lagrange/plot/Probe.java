package lagrange.plot;

/**
 * The parameter t* at which the pyramid shows Neville's blends: it follows the pointer's x while
 * no button is down, unless it is held ('t', and an opened file's t*), so that the pointer can go
 * to a point or a key without moving it; an arrow key moves it by one pixel, so that a student
 * can stop exactly on a node. It stays on the plot's columns, 0 to columns - 1.
 */
final class Probe {

    private final double last;
    private double t;
    private boolean held;

    /** A probe over columns 0..columns-1, starting halfway. */
    Probe(int columns) {
        last = columns - 1;
        t = Math.floor(last / 2);
    }

    double t() {
        return t;
    }

    boolean isHeld() {
        return held;
    }

    /** Holds t* where it is, or lets it follow the pointer again. */
    void hold(boolean hold) {
        held = hold;
    }

    /** The pointer moved to x with no button down: t* follows it unless held. */
    void hover(double x) {
        if (!held) {
            follow(x);
        }
    }

    /** t* goes to x, held or not (a file's t*, an arrow's step). */
    void follow(double x) {
        t = Math.max(0, Math.min(x, last));
    }

    /** One pixel column right (+1) or left (-1). */
    void step(int direction) {
        follow(t + direction);
    }
}
