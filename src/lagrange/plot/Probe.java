package lagrange.plot;

/**
 * The parameter t* at which the pyramid shows Neville's blends: it follows the pointer's x while
 * no button is down, and an arrow key moves it by one pixel, so that a student can stop exactly
 * on a node. It stays on the plot's columns, 0 to columns - 1.
 */
final class Probe {

    private final double last;
    private double t;

    /** A probe over columns 0..columns-1, starting halfway. */
    Probe(int columns) {
        last = columns - 1;
        t = Math.floor(last / 2);
    }

    double t() {
        return t;
    }

    /** The pointer moved to x with no button down. */
    void follow(double x) {
        t = Math.max(0, Math.min(x, last));
    }

    /** One pixel column right (+1) or left (-1). */
    void step(int direction) {
        follow(t + direction);
    }
}
