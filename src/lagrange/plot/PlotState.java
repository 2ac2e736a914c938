package lagrange.plot;

import java.util.List;
import java.util.Optional;
import lagrange.Neville.Method;
import lagrange.mode.Words;

/**
 * What a saved function plot holds, as a file gives it: read by {@code lagrange.files}, applied
 * by {@link FunctionPlot#restore}, which checks it by the plot's own rules.
 *
 * @param constraints every constraint, in use or hidden, in order
 * @param n how many of them the polynomial goes through (the first n)
 * @param selected the selected constraint, or -1 for none
 * @param method recursive or iterative
 * @param pyramid the pyramid view (issue 11), when the file has it on
 * @param explain the explanation shown (issue 18), OFF when the file has none
 */
public record PlotState(List<Constraint> constraints, int n, int selected, Method method,
                        Optional<Pyramid> pyramid, Explanation explain) {

    /** One constraint P(t) = y, in window pixels. */
    public record Constraint(double t, double y) {
    }

    /** The pyramid view: the probe at t* (pixels) and the level j of intermediate polynomials shown. */
    public record Pyramid(double probe, int level) {
    }

    public PlotState {
        constraints = List.copyOf(constraints);
        if (explain == null) {
            throw new IllegalArgumentException("explain is null: OFF when none is shown");
        }
    }

    /**
     * Why a plot of {@code columns} pixel columns cannot show this state's selection or pyramid,
     * or "": a selection that is not a point in use, a probe off the columns, a level the points
     * do not have. The constraints themselves are the plot's {@link Constraints#restore} to check.
     */
    String refusal(int columns) {
        boolean nFits = n >= 1 && n <= constraints.size();
        if (!nFits) {
            return "";
        }
        if (selected < -1 || selected >= n) {
            return "selected is " + selected + ": it must be a point in use, 0 to " + (n - 1) + ", or none";
        }
        return pyramid.map(saved -> pyramidRefusal(saved, columns)).orElse("");
    }

    /** Why the pyramid's probe or level cannot be shown over the n points on {@code columns} columns, or "". */
    private String pyramidRefusal(Pyramid saved, int columns) {
        double last = columns - 1;
        if (!(saved.probe() >= 0 && saved.probe() <= last)) {
            return "probe is " + Words.number(saved.probe()) + ": t* is a column of the plot, 0 to "
                    + Words.number(last);
        }
        int lowest = Math.min(lagrange.plot.Pyramid.FIRST_LEVEL, n - 1);
        if (saved.level() < lowest || saved.level() > n - 1) {
            return "level is " + saved.level() + ": with n = " + n + " the pyramid's levels are "
                    + (lowest == n - 1 ? "only " + lowest : lowest + " to " + (n - 1));
        }
        return "";
    }

    /** A state from before issue 18: no explanation shown. */
    public PlotState(List<Constraint> constraints, int n, int selected, Method method, Optional<Pyramid> pyramid) {
        this(constraints, n, selected, method, pyramid, Explanation.OFF);
    }
}
