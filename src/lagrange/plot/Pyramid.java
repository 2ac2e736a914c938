package lagrange.plot;

import lagrange.mode.Mode.Arrow;

/**
 * The function plot's view of Neville's algorithm at work, shown and hidden with 'v': a probe at
 * t*, the intermediate polynomials of one level j (UP / DOWN) and the level below that they
 * blend, and the whole pyramid of values at t* ({@link ProbeValues}). What is computed from the
 * constraints is computed again only after they change.
 */
public final class Pyramid {

    /** The level shown first: the lines through neighbours, the lecture's G and B. */
    static final int FIRST_LEVEL = 1;
    /** Runs of up to this many constraints are named by every index (P0123), longer by their ends (P0..4). */
    static final int LONGEST_WRITTEN_RUN = 4;

    private final Constraints constraints;
    private final Probe probe;
    private final RunCurves curves;
    private final ProbeValues values;
    private boolean shown;
    /** The level last chosen; shown clamped to 1..n-1, so it comes back when n grows again. */
    private int chosenLevel = FIRST_LEVEL;

    Pyramid(Constraints constraints, double[] columns) {
        this.constraints = constraints;
        probe = new Probe(columns.length);
        curves = new RunCurves(constraints, columns);
        values = new ProbeValues(constraints, probe);
    }

    public boolean isShown() {
        return shown;
    }

    void toggle() {
        shown = !shown;
    }

    /** As a file left it: shown or not, the probe at t* (kept on the columns) and the level chosen. */
    void restore(boolean shown, double probe, int level) {
        this.shown = shown;
        this.probe.follow(probe);
        // a file's t* is what it shows: the pointer, which must enter the window for keys, must not move it
        this.probe.hold(shown);
        chosenLevel = Math.max(FIRST_LEVEL, level);
    }

    /** The probe's parameter t*, a pixel column. */
    public double probe() {
        return probe.t();
    }

    /** The chosen level j, within 1..n-1; 0 when n = 1, as one point has no blends. */
    public int level() {
        int top = constraints.n() - 1;
        return top == 0 ? 0 : Math.max(FIRST_LEVEL, Math.min(chosenLevel, top));
    }

    /** The pointer moved to (x, ...) with no button down: the probe follows its x, unless held. */
    void hover(double x) {
        probe.hover(x);
    }

    /** Whether t* is held where it is, deaf to the pointer. */
    public boolean probeHeld() {
        return probe.isHeld();
    }

    /** 't': holds t* where it is, or frees it to follow the pointer again. */
    void toggleHold() {
        probe.hold(!probe.isHeld());
    }

    /** LEFT / RIGHT step the probe, UP / DOWN the level; returns what to tell the user, or "". */
    String arrow(Arrow arrow) {
        int top = constraints.n() - 1;
        switch (arrow) {
            case LEFT -> probe.step(-1);
            case RIGHT -> probe.step(1);
            case UP -> {
                if (top == 0) {
                    return "one point blends nothing: press . for more points";
                }
                if (level() == top) {
                    return "level " + top + " is the top: the polynomial through all " + constraints.n() + " points";
                }
                chosenLevel = level() + 1;
            }
            case DOWN -> {
                if (level() <= FIRST_LEVEL) {
                    return "level 1 is the lowest blend: the lines through neighbouring points";
                }
                chosenLevel = level() - 1;
            }
        }
        return "";
    }

    /** Whether there is a pyramid: not when two constraints in use share a t. */
    public boolean hasPolynomial() {
        return constraints.sharedT().isEmpty();
    }

    /** The values at t*, up to date; only when {@link #hasPolynomial()}. */
    public ProbeValues atProbe() {
        return values.refresh();
    }

    /**
     * The polynomial through constraints i..i+j at every pixel column: the model's own array,
     * valid until the next edit; only when {@link #hasPolynomial()}.
     */
    public double[] curve(int j, int i) {
        return curves.curve(j, i);
    }


    /** Goldman's name of the polynomial through constraints i..i+j: P2, P01, P012, P0123, P0..4. */
    public static String name(int j, int i) {
        if (j + 1 > LONGEST_WRITTEN_RUN) {
            return "P" + i + ".." + (i + j);
        }
        StringBuilder name = new StringBuilder("P");
        for (int k = i; k <= i + j; k++) {
            name.append(k);
        }
        return name.toString();
    }

    /** How many levels were sampled as curves, for tests. */
    int samplings() {
        return curves.samplings;
    }

    int computations() {
        return values.computations;
    }
}
