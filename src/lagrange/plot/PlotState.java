package lagrange.plot;

import java.util.List;
import java.util.Optional;
import lagrange.Neville.Method;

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

    /** A state from before issue 18: no explanation shown. */
    public PlotState(List<Constraint> constraints, int n, int selected, Method method, Optional<Pyramid> pyramid) {
        this(constraints, n, selected, method, pyramid, Explanation.OFF);
    }
}
