package lagrange;

import java.util.Arrays;
import lagrange.Neville.Method;

/**
 * Part A of the lecture: constraints (t, y) in window pixels that the user selects and drags, and
 * the polynomial through the first n of them sampled at every pixel column. The samples are
 * computed again only after an edit, when they are next asked for.
 */
public final class FunctionPlot implements Mode {

    /** Keys '0'..'9' reach every constraint, and the recursion (2^n calls a sample) stays fast. */
    public static final int MAX_CONSTRAINTS = 10;

    private static final double[] LECTURE_TS = {10, 100, 200, 400, 590};
    private static final double[] LECTURE_YS = {500, 300, 200, 400, 300};

    private final Area area;
    private final double[] ts = new double[MAX_CONSTRAINTS];
    private final double[] ys = new double[MAX_CONSTRAINTS];
    private int count;
    private int n;
    private int selected = -1;
    private Method method = Method.RECURSIVE;
    private boolean dragging;
    private double grabX;
    private double grabY;
    private String notice = "";

    private final double[] columns;
    private final double[] curve;
    private boolean stale = true;
    private String curveProblem = "";
    /** How often the curve was computed: tests check that a frame without an edit costs nothing. */
    int computations;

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
        this.area = area;
        this.columns = new double[columns];
        Arrays.setAll(this.columns, x -> x);
        curve = new double[columns];
        count = LECTURE_TS.length;
        n = count;
        for (int i = 0; i < count; i++) {
            ts[i] = area.clampX(LECTURE_TS[i]);
            ys[i] = area.clampY(LECTURE_YS[i]);
        }
    }

    @Override
    public String name() {
        return "function plot";
    }

    @Override
    public String help() {
        return "press + drag: move the nearest point   0-9: select a point   r / i: recursive / iterative\n"
                + ", / .: fewer / more points   p: snap picture   TAB: next mode";
    }

    @Override
    public void press(double x, double y) {
        notice = "";
        selected = nearest(x, y);
        dragging = true;
        grabX = x - ts[selected];
        grabY = y - ys[selected];
    }

    @Override
    public void drag(double x, double y) {
        if (dragging && selected >= 0) {
            // the grabbed spot of the point stays under the mouse; the point never leaves the area
            ts[selected] = area.clampX(x - grabX);
            ys[selected] = area.clampY(y - grabY);
            stale = true;
        }
    }

    @Override
    public void release() {
        dragging = false;
    }

    @Override
    public void key(char key, double mouseX, double mouseY) {
        notice = "";
        if (key >= '0' && key <= '9') {
            int digit = key - '0';
            if (digit < n) {
                selected = digit;
                dragging = false; // the drag goes on moving nothing, not the point just selected
            } else {
                notice = "there is no point " + digit + ": points 0.." + (n - 1) + " are in use";
            }
        } else if (key == 'r' || key == 'i') {
            method = key == 'r' ? Method.RECURSIVE : Method.ITERATIVE;
            stale = true;
        } else if (key == ',') {
            if (n == 1) {
                notice = "at least one point: through one point the polynomial is a constant";
            }
            setN(n - 1);
        } else if (key == '.') {
            more(mouseX, mouseY);
        }
    }

    private void setN(int wanted) {
        n = Math.max(1, Math.min(wanted, count));
        if (selected >= n) {
            selected = -1;
            dragging = false; // a hidden point is not dragged on: the drag ends with its point
        }
        stale = true;
    }

    /** '.' shows the next hidden point, or when all are in use appends one at the mouse. */
    private void more(double x, double y) {
        if (n < count) {
            setN(n + 1);
            return;
        }
        if (count == MAX_CONSTRAINTS) {
            notice = "at most " + MAX_CONSTRAINTS + " points (keys 0-9)";
            return;
        }
        double t = area.clampX(x);
        for (int i = 0; i < count; i++) {
            if (ts[i] == t) {
                notice = "no point added: point " + i + " already has t = " + format(t);
                return;
            }
        }
        ts[count] = t;
        ys[count] = area.clampY(y);
        selected = count++;
        dragging = false;
        setN(count);
    }

    /**
     * The polynomial's value at every pixel column x = 0..width-1, or null when it has none
     * (two constraints in use share a t; {@link #message()} says which). The array is the
     * model's own, refreshed only after an edit: read it, do not keep or change it.
     */
    public double[] curve() {
        if (stale) {
            stale = false;
            computations++;
            curveProblem = sharedT();
            if (curveProblem.isEmpty()) {
                Neville.sample(method, Arrays.copyOf(ts, n), Arrays.copyOf(ys, n), columns, curve);
            }
        }
        return curveProblem.isEmpty() ? curve : null;
    }

    /** Why the constraints in use have no polynomial (two share a t), or "". */
    private String sharedT() {
        for (int i = 0; i < n; i++) {
            for (int k = 0; k < i; k++) {
                if (ts[k] == ts[i]) {
                    return "no curve: points " + k + " and " + i + " have the same t = " + format(ts[i])
                            + "; drag one aside";
                }
            }
        }
        return "";
    }

    /** A refused edit, and why there is no curve: both, when both apply. */
    @Override
    public String message() {
        curve();
        return notice.isEmpty() || curveProblem.isEmpty() ? notice + curveProblem : notice + "; " + curveProblem;
    }

    /** The constraint nearest (x, y) among those in use. */
    private int nearest(double x, double y) {
        int best = 0;
        for (int i = 1; i < n; i++) {
            if (Math.hypot(ts[i] - x, ys[i] - y) < Math.hypot(ts[best] - x, ys[best] - y)) {
                best = i;
            }
        }
        return best;
    }

    private static String format(double v) {
        return v == Math.rint(v) ? Long.toString((long) v) : Double.toString(v);
    }

    /** How many constraints the polynomial goes through (the first n). */
    public int n() {
        return n;
    }

    /** How many constraints there are, in use or hidden. */
    public int count() {
        return count;
    }

    /** The selected constraint, or -1 if none is. */
    public int selected() {
        return selected;
    }

    public Method method() {
        return method;
    }

    public double t(int i) {
        return ts[check(i)];
    }

    public double y(int i) {
        return ys[check(i)];
    }

    private int check(int i) {
        if (i < 0 || i >= count) {
            throw new IllegalArgumentException("no constraint " + i + " of " + count);
        }
        return i;
    }
}
