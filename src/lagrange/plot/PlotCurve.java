package lagrange.plot;

import lagrange.Neville;
import lagrange.Neville.Method;

/**
 * The function plot's polynomial through the constraints in use, sampled at every pixel column
 * by the chosen method, computed again only after an edit, when it is next asked for: a frame
 * without an edit costs nothing.
 */
final class PlotCurve {

    private final Constraints constraints;
    private final double[] columns;
    private final double[] values;
    private boolean stale = true;
    private String problem = "";
    /** How often the curve was computed: tests check that a frame without an edit costs nothing. */
    int computations;

    PlotCurve(Constraints constraints, double[] columns) {
        this.constraints = constraints;
        this.columns = columns;
        values = new double[columns.length];
    }

    /** A constraint, n or the method changed. */
    void edited() {
        stale = true;
    }

    /** The samples by {@code method}, or null when two constraints in use share a t ({@link #problem}). */
    double[] values(Method method) {
        if (stale) {
            stale = false;
            computations++;
            problem = constraints.sharedT();
            if (problem.isEmpty()) {
                Neville.sample(method, constraints.usedTs(), constraints.usedYs(), columns, values);
            }
        }
        return problem.isEmpty() ? values : null;
    }

    /** Why there is no curve (two constraints in use share a t), or "", as of the last {@link #values}. */
    String problem() {
        return problem;
    }
}
