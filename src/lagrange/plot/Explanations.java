package lagrange.plot;

import java.util.function.DoubleSupplier;

/**
 * Which of the lesson's explanations the plot shows ('e' cycles them), and what each one
 * computes from the constraints in use and the probe's t*: made again only when the
 * constraints changed (the curves and the uniqueness checks) or the probe moved too (the
 * recursion's calls and the rounds of F), when next asked for.
 */
public final class Explanations {

    /** Said when the key idea is shown with other than three points in use. */
    static final String NEEDS_THREE = "the key idea blends three points: press , or . until n = 3";

    private final Constraints constraints;
    private final double[] columns;
    private final DoubleSupplier probe;
    private Explanation shown = Explanation.OFF;

    private KeyIdea keyIdea;
    private Uniqueness uniqueness;
    private int madeAtEdits = -1;
    private RecursionTrace recursion;
    private IterationTrace iteration;
    private int tracedAtEdits = -1;
    private double tracedAtProbe = Double.NaN;

    Explanations(Constraints constraints, double[] columns, DoubleSupplier probe) {
        this.constraints = constraints;
        this.columns = columns;
        this.probe = probe;
    }

    /** The explanation shown, or OFF. */
    public Explanation shown() {
        return shown;
    }

    /** 'e': the next explanation; returns what to tell the user ("" or that the key idea needs three points). */
    String next() {
        shown = shown.next();
        return problem();
    }

    /** As a file left it. */
    void restore(Explanation explanation) {
        shown = explanation;
    }

    /** The probe's t*, where the traces run. */
    public double probe() {
        return probe.getAsDouble();
    }

    /**
     * Why the shown explanation has nothing to show, or "": the key idea with other than three
     * points, any of them when two constraints in use share a t (there is no polynomial).
     */
    public String problem() {
        if (shown == Explanation.KEY_IDEA && constraints.n() != 3) {
            return NEEDS_THREE + " (n = " + constraints.n() + " now)";
        }
        return shown == Explanation.OFF ? "" : constraints.sharedT();
    }

    /** G, B and R through points 0..2; only when the key idea is shown and {@link #problem()} is "". */
    public KeyIdea keyIdea() {
        refreshMade();
        if (keyIdea == null) {
            keyIdea = new KeyIdea(constraints.usedTs(), constraints.usedYs(), columns);
        }
        return keyIdea;
    }

    /** The three forms compared at every column; only when {@link #problem()} is "". */
    public Uniqueness uniqueness() {
        refreshMade();
        if (uniqueness == null) {
            uniqueness = new Uniqueness(constraints.usedTs(), constraints.usedYs(), columns);
        }
        return uniqueness;
    }

    /** f(0, t*, n-1), its calls counted; only when {@link #problem()} is "". */
    public RecursionTrace recursion() {
        refreshTraced();
        if (recursion == null) {
            recursion = new RecursionTrace(constraints.usedTs(), constraints.usedYs(), tracedAtProbe);
        }
        return recursion;
    }

    /** F after each round at t*; only when {@link #problem()} is "". */
    public IterationTrace iteration() {
        refreshTraced();
        if (iteration == null) {
            iteration = new IterationTrace(constraints.usedTs(), constraints.usedYs(), tracedAtProbe);
        }
        return iteration;
    }

    private void refreshMade() {
        if (madeAtEdits != constraints.edits()) {
            keyIdea = null;
            uniqueness = null;
            madeAtEdits = constraints.edits();
        }
    }

    private void refreshTraced() {
        double t = probe();
        if (tracedAtEdits != constraints.edits() || tracedAtProbe != t) {
            recursion = null;
            iteration = null;
            tracedAtEdits = constraints.edits();
            tracedAtProbe = t;
        }
    }
}
