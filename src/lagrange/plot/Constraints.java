package lagrange.plot;

import java.util.Arrays;
import lagrange.mode.Area;
import lagrange.mode.Placement;
import lagrange.mode.Words;

/**
 * The function plot's constraints (t, y) in window pixels: up to {@link #MAX} of them, of which
 * the first n are in use (the polynomial goes through those) and the rest hidden but kept, so
 * that ',' then '.' brings a point back where it was. Every point stays inside the area.
 */
final class Constraints {

    /** Keys '0'..'9' reach every constraint, and the recursion (2^n calls a sample) stays fast. */
    static final int MAX = 10;

    private final Area area;
    private final double[] ts = new double[MAX];
    private final double[] ys = new double[MAX];
    private int count;
    private int n;
    /** Counts the changes, so that what is computed from the constraints knows when to compute again. */
    private int edits;

    /** The given constraints, all in use, each clamped into {@code area}. */
    Constraints(Area area, double[] ts, double[] ys) {
        this.area = area;
        for (int i = 0; i < ts.length; i++) {
            this.ts[i] = area.clampX(ts[i]);
            this.ys[i] = area.clampY(ys[i]);
        }
        count = ts.length;
        n = count;
    }

    /**
     * Replaces every constraint by these, the first {@code used} in use, each placed by
     * {@code placement} (moved into the area when it lies on the stage but outside it, which the
     * placement then says); or says why not and changes nothing: none or more than {@link #MAX},
     * a point off the stage, two on one t (as '.' refuses), or {@code used} outside 1..count.
     */
    String restore(double[] newTs, double[] newYs, int used, Placement placement) {
        if (newTs.length < 1 || newTs.length > MAX) {
            return "constraints: a plot has 1 to " + MAX + " points (keys 0-9), not " + newTs.length;
        }
        for (int i = 0; i < newTs.length; i++) {
            String off = placement.refusal(i, newTs[i], newYs[i]);
            if (!off.isEmpty()) {
                return off;
            }
            for (int k = 0; k < i; k++) {
                if (area.clampX(newTs[k]) == area.clampX(newTs[i])) {
                    return "constraints " + k + " and " + i + " have the same t = " + format(area.clampX(newTs[i]))
                            + ": no polynomial goes through both";
                }
            }
        }
        if (used < 1 || used > newTs.length) {
            return "n is " + used + ": it must be 1 to " + newTs.length + ", the number of constraints";
        }
        for (int i = 0; i < newTs.length; i++) {
            double[] placed = placement.place(i, newTs[i], newYs[i]);
            ts[i] = placed[0];
            ys[i] = placed[1];
        }
        count = newTs.length;
        n = used;
        edits++; // what was computed from the old constraints is out of date, even at the same n
        return "";
    }

    int n() {
        return n;
    }

    /** Grows with every change of a constraint or of n: equal counts mean equal constraints. */
    int edits() {
        return edits;
    }

    Area area() {
        return area;
    }

    int count() {
        return count;
    }

    double t(int i) {
        return ts[i];
    }

    double y(int i) {
        return ys[i];
    }

    /** The nodes and values in use, fresh copies for {@link lagrange.Neville}. */
    double[] usedTs() {
        return Arrays.copyOf(ts, n);
    }

    double[] usedYs() {
        return Arrays.copyOf(ys, n);
    }

    /**
     * Moves constraint i to (t, y), clamped into the area. A point pushed against the left or
     * right edge stops a pixel short of any other point already there, so that the two keep
     * distinct t and the curve stays; only a point let go exactly on another's t removes it.
     */
    void move(int i, double t, double y) {
        double clamped = area.clampX(t);
        double inward = clamped > t ? 1 : clamped < t ? -1 : 0;
        while (inward != 0 && takenByAnother(i, clamped) && area.contains(clamped + inward, area.top(), 0)) {
            clamped += inward;
        }
        ts[i] = clamped;
        ys[i] = area.clampY(y);
        edits++;
    }

    private boolean takenByAnother(int i, double t) {
        for (int k = 0; k < count; k++) {
            if (k != i && ts[k] == t) {
                return true;
            }
        }
        return false;
    }

    /** Puts the first {@code wanted} constraints in use, at least 1 and at most all. */
    void use(int wanted) {
        n = Math.max(1, Math.min(wanted, count));
        edits++;
    }

    /**
     * Appends a constraint at (t, y), clamped, and puts all in use; or says why not: there are
     * {@link #MAX} already, or another constraint has that t.
     */
    String append(double t, double y) {
        if (count == MAX) {
            return "at most " + MAX + " points (keys 0-9)";
        }
        double clamped = area.clampX(t);
        for (int i = 0; i < count; i++) {
            if (ts[i] == clamped) {
                return "no point added: point " + i + " already has t = " + format(clamped);
            }
        }
        ts[count] = clamped;
        ys[count++] = area.clampY(y);
        n = count;
        edits++;
        return "";
    }

    /** The last drawn (topmost) constraint in use nearest (x, y). */
    int nearest(double x, double y) {
        int best = n - 1;
        for (int i = n - 2; i >= 0; i--) {
            if (Math.hypot(ts[i] - x, ys[i] - y) < Math.hypot(ts[best] - x, ys[best] - y)) {
                best = i;
            }
        }
        return best;
    }

    /** Why the constraints in use have no polynomial (two share a t), or "". */
    String sharedT() {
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

    /** A whole number without ".0", as the window shows pixels; exactly, however large. */
    static String format(double v) {
        return Words.number(v);
    }
}
