package lagrange.curve;

/**
 * The keys that choose Part B's curves: 'u' the lecture's next t-values, 'j' / 'c' / 'g' show or
 * hide the J-spline / the Catmull-Rom curve / the global polynomial, '[' / ']' s a quarter down /
 * up; upper case as lower.
 */
final class CurveKeys {

    private CurveKeys() {
    }

    /** Does what {@code key} asks of the curves through {@code count} points; returns what the window should say, or "". */
    static String type(Curves curves, CurveSettings settings, int count, char key) {
        switch (key) {
            case 'u', 'U' -> {
                settings.nextParametrization();
                curves.forget(Scheme.LECTURE);
            }
            case 'j', 'J' -> curves.toggle(Scheme.J_SPLINE);
            case 'c', 'C' -> curves.toggle(Scheme.CATMULL_ROM);
            case 'g', 'G' -> {
                if (!settings.shows(Scheme.GLOBAL) && count > GlobalCurve.MOST_POINTS) {
                    return GlobalCurve.TOO_MANY;
                }
                curves.toggle(Scheme.GLOBAL);
            }
            case '[', ']' -> {
                return stepS(curves, settings, key == ']' ? 1 : -1);
            }
            default -> {
                // a key of the points or of another mode: nothing happens here
            }
        }
        return "";
    }

    private static String stepS(Curves curves, CurveSettings settings, int quarters) {
        if (!settings.stepS(quarters)) {
            return "s stays between " + CurveSettings.format(CurveSettings.MIN_S)
                    + " and " + CurveSettings.format(CurveSettings.MAX_S);
        }
        curves.forget(Scheme.J_SPLINE);
        return settings.shows(Scheme.J_SPLINE) ? "" : "s = " + CurveSettings.format(settings.s()) + ": press j to show the J-spline";
    }
}
