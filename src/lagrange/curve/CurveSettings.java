package lagrange.curve;

import java.util.EnumSet;
import java.util.Set;
import lagrange.Subdivision.Parametrization;

/**
 * Which curves the curve mode shows and how: the t-values of the lecture's scheme, the J-spline's
 * s, and whether the J-spline, the Catmull-Rom curve and the global polynomial are drawn beside it. s moves in quarters
 * and is kept as a count of quarters, so that every value it takes is exact and its name is found
 * by an exact comparison.
 */
public final class CurveSettings {

    /** The least and the most s, in quarters: -1 and 3 (beyond them J_s only wiggles or shrinks). */
    static final int MIN_QUARTERS = -4;
    static final int MAX_QUARTERS = 12;
    private static final double QUARTERS_PER_UNIT = 4;
    static final double MIN_S = MIN_QUARTERS / QUARTERS_PER_UNIT;
    static final double MAX_S = MAX_QUARTERS / QUARTERS_PER_UNIT;
    /**
     * The Catmull-Rom curve's knot exponent: centripetal, the one of the family that never makes a
     * cusp or a loop within an edge (Yuksel, Schaefer and Keyser 2011).
     */
    public static final double CATMULL_ROM_ALPHA = 1.0 / 2;
    /** J_0.5, Rossignac's own compromise between passing through the points and smoothing them. */
    private static final double DEFAULT_S = 0.5;

    private Parametrization parametrization = Parametrization.CHORDAL;
    private double s = DEFAULT_S;
    private final Set<Scheme> shown = EnumSet.of(Scheme.LECTURE);

    public Parametrization parametrization() {
        return parametrization;
    }

    /** The next t-values: chordal, centripetal, uniform, and round again. */
    void nextParametrization() {
        parametrization = switch (parametrization) {
            case CHORDAL -> Parametrization.CENTRIPETAL;
            case CENTRIPETAL -> Parametrization.UNIFORM;
            case UNIFORM -> Parametrization.CHORDAL;
        };
    }

    /** The J-spline's s, from -1 to 3. */
    public double s() {
        return s;
    }

    /**
     * Moves s to the next quarter above (+1) or below (-1) it: 0.5 to 0.75, 0.33 to 0.5 or 0.25.
     * Returns false, leaving s, if that would leave -1..3.
     */
    boolean stepS(int direction) {
        double quarters = s * QUARTERS_PER_UNIT;
        double wanted = (direction > 0 ? Math.floor(quarters) + 1 : Math.ceil(quarters) - 1) / QUARTERS_PER_UNIT;
        if (wanted < MIN_S || wanted > MAX_S) {
            return false;
        }
        s = wanted;
        return true;
    }

    /** Why a file's s cannot be drawn, or "" when it lies in -1..3. */
    static String refusal(double s) {
        return s >= MIN_S && s <= MAX_S ? ""
                : "jSpline.s is " + format(s) + ": the J-spline is drawn for s from " + format(MIN_S) + " to "
                        + format(MAX_S);
    }

    /**
     * As a file left them: the t-values, s (as it is: see {@link #refusal}), and which of the
     * J-spline, the global polynomial and the Catmull-Rom curve are shown.
     */
    void restore(Parametrization parametrization, double s, boolean jSplineShown, boolean globalShown,
            boolean catmullRomShown) {
        this.parametrization = parametrization;
        this.s = s;
        shown.retainAll(EnumSet.of(Scheme.LECTURE));
        if (jSplineShown) {
            shown.add(Scheme.J_SPLINE);
        }
        if (globalShown) {
            shown.add(Scheme.GLOBAL);
        }
        if (catmullRomShown) {
            shown.add(Scheme.CATMULL_ROM);
        }
    }

    /** Whether {@code scheme} is drawn; the lecture's always is. */
    public boolean shows(Scheme scheme) {
        return shown.contains(scheme);
    }

    /** Shows a hidden J-spline, Catmull-Rom or global curve, hides a shown one. */
    void toggle(Scheme scheme) {
        if (scheme == Scheme.LECTURE) {
            throw new IllegalArgumentException("the lecture's curve is always shown");
        }
        if (!shown.remove(scheme)) {
            shown.add(scheme);
        }
    }

    /** The name of the t-values as the window and the snapshots write it: "chordal", ... */
    public static String name(Parametrization parametrization) {
        return parametrization.name().toLowerCase(java.util.Locale.ROOT);
    }

    /** The name J_s has at this s in the J-splines paper, or "" where it has none. */
    public static String name(double s) {
        if (s == 0) {
            return "four-point";
        } else if (s == 0.5) {
            return "Jarek's";
        } else if (s == 1) {
            return "cubic B-spline";
        } else if (s == 1.5) {
            return "quintic B-spline";
        }
        return "";
    }

    /** s as the window writes it: "0.5", "-1", "2.75". */
    public static String format(double s) {
        return lagrange.mode.Words.number(s);
    }
}
