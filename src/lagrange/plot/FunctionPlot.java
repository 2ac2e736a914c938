package lagrange.plot;

import java.util.Arrays;
import lagrange.Neville.Method;
import lagrange.mode.Area;
import lagrange.mode.Grab;
import lagrange.mode.Mode;
import lagrange.mode.Placement;

/**
 * Part A of the lecture: constraints (t, y) in window pixels that the user selects and drags, and
 * the polynomial through the first n of them sampled at every pixel column. The samples are
 * computed again only after an edit, when they are next asked for.
 */
public final class FunctionPlot implements Mode {

    /** Keys '0'..'9' reach every constraint, and the recursion (2^n calls a sample) stays fast. */
    public static final int MAX_CONSTRAINTS = Constraints.MAX;

    private static final double[] LECTURE_TS = {10, 100, 200, 400, 590};
    private static final double[] LECTURE_YS = {500, 300, 200, 400, 300};

    private final Constraints constraints;
    private final Pyramid pyramid;
    private final Explanations explanations;
    private final Grab grab = new Grab();
    private int selected = -1;
    private Method method = Method.RECURSIVE;
    private String notice = "";

    private final PlotCurve curve;
    /** The plot's pixel columns, 0..columns-1: where the probe t* may stand. */
    private final int columns;

    /** A plot over a whole window of the given size in pixels, with the lecture's five constraints. */
    public FunctionPlot(int width, int height) {
        this(width, Area.window(width, height));
    }

    /**
     * A plot sampled at pixel columns 0..columns-1, with the lecture's five constraints, which
     * stay inside {@code area}.
     */
    public FunctionPlot(int columns, Area area) {
        if (columns < 1) {
            throw new IllegalArgumentException("a plot needs at least one column, not " + columns);
        }
        this.columns = columns;
        constraints = new Constraints(area, LECTURE_TS, LECTURE_YS);
        double[] xs = new double[columns];
        Arrays.setAll(xs, x -> x);
        curve = new PlotCurve(constraints, xs);
        pyramid = new Pyramid(constraints, xs);
        explanations = new Explanations(constraints, xs, pyramid::probe);
    }

    /**
     * Opens a saved plot: its constraints, n, selection, method, pyramid view (shown, probe,
     * level; off when the state has none) and explanation, by the plot's own rules ({@link Constraints#restore}).
     * A value the plot can show is taken as it is; a point on the stage but outside the area is
     * moved in and {@link #message()} says so; anything else is refused by name: a probe off
     * the plot's columns, a level the points do not have. Returns "" or what was refused; a
     * refused state changes nothing.
     */
    public String restore(PlotState state) {
        String refused = state.refusal(columns);
        if (!refused.isEmpty()) {
            return refused;
        }
        Placement placement = new Placement(constraints.area(), "constraints");
        refused = constraints.restore(
                state.constraints().stream().mapToDouble(PlotState.Constraint::t).toArray(),
                state.constraints().stream().mapToDouble(PlotState.Constraint::y).toArray(), state.n(), placement);
        if (refused.isEmpty()) {
            selected = state.selected();
            method = state.method();
            pyramid.restore(state.pyramid().isPresent(), state.pyramid().map(PlotState.Pyramid::probe)
                    .orElse(pyramid.probe()), state.pyramid().map(PlotState.Pyramid::level).orElse(pyramid.level()));
            explanations.restore(state.explain());
            notice = placement.note();
            grab.end();
            curve.edited();
        }
        return refused;
    }

    @Override
    public String name() {
        return "function plot";
    }

    @Override
    public String help() {
        return "drag: move   0-9: select   , / .: fewer / more points (. at the mouse)   e: explain\n"
                + "v: pyramid   t: hold t*   \u2190 / \u2192: t*   \u2191 / \u2193: level   r / i: recursive / iterative";
    }

    @Override
    public void press(double x, double y) {
        notice = "";
        selected = constraints.nearest(x, y);
        grab.take(selected, x, y, constraints.t(selected), constraints.y(selected));
    }

    @Override
    public void drag(double x, double y) {
        if (grab.isHeld()) {
            constraints.move(grab.index(), grab.x(x), grab.y(y));
            curve.edited();
        }
    }

    @Override
    public void release() {
        grab.end();
    }

    @Override
    public void key(char key, double mouseX, double mouseY) {
        notice = PlotKeys.type(this, key, mouseX, mouseY);
    }

    @Override
    public void arrow(Arrow arrow) {
        notice = pyramid.isShown() ? pyramid.arrow(arrow)
                : "the arrows move the probe and the level of Neville's pyramid: press v to show it";
    }

    @Override
    public void hover(double x, double y) {
        pyramid.hover(x);
    }

    /** Selects constraint {@code digit} ('0'-'9'); a problem, or "". */
    String select(int digit) {
        if (digit >= constraints.n()) {
            return "no point " + digit + ": they are numbered 0 to " + (constraints.n() - 1);
        }
        selected = digit;
        grab.end(); // the drag goes on moving nothing, not the point just selected
        return "";
    }

    void use(Method method) {
        this.method = method;
        curve.edited();
    }

    /** The polynomial through the first {@code wanted} constraints (',' and '.'). */
    void use(int wanted) {
        constraints.use(wanted);
        if (selected >= constraints.n()) {
            selected = -1;
            grab.end(); // a hidden point is not dragged on: the drag ends with its point
        }
        curve.edited();
    }

    /** '.' shows the next hidden point, or when all are in use appends one at the mouse; a problem, or "". */
    String more(double x, double y) {
        if (constraints.n() < constraints.count()) {
            use(constraints.n() + 1);
            return "";
        }
        String refused = constraints.append(x, y);
        if (refused.isEmpty()) {
            selected = constraints.count() - 1;
            grab.end();
            curve.edited();
        }
        return refused;
    }

    /**
     * The polynomial's value at every pixel column x = 0..width-1, or null when it has none
     * (two constraints in use share a t; {@link #message()} says which). The array is the
     * model's own, refreshed only after an edit: read it, do not keep or change it.
     */
    public double[] curve() {
        return curve.values(method);
    }

    /** A refused edit, and why there is no curve: both, when both apply. */
    @Override
    public String message() {
        curve();
        String problem = curve.problem();
        return notice.isEmpty() || problem.isEmpty() ? notice + problem : notice + "; " + problem;
    }

    /** How many constraints the polynomial goes through (the first n). */
    public int n() {
        return constraints.n();
    }

    /** How many constraints there are, in use or hidden. */
    public int count() {
        return constraints.count();
    }

    /** The area the constraints stay in. */
    public Area area() {
        return constraints.area();
    }

    /** Neville's pyramid over this plot's constraints, shown or not ('v'). */
    public Pyramid pyramid() {
        return pyramid;
    }

    /** The lesson's explanations of this plot, shown one at a time ('e'), and what they compute. */
    public Explanations explanations() {
        return explanations;
    }

    /** The selected constraint, or -1 if none is. */
    public int selected() {
        return selected;
    }

    public Method method() {
        return method;
    }

    public double t(int i) {
        return constraints.t(check(i));
    }

    public double y(int i) {
        return constraints.y(check(i));
    }

    /** How often the curve was computed (for tests: a frame without an edit costs nothing). */
    int curveComputations() {
        return curve.computations;
    }

    private int check(int i) {
        if (i < 0 || i >= constraints.count()) {
            throw new IllegalArgumentException("no constraint " + i + " of " + constraints.count());
        }
        return i;
    }
}
