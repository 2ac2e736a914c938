package lagrange.curve;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import lagrange.Subdivision;
import lagrange.mode.Area;
import lagrange.mode.Grab;
import lagrange.mode.Mode;
import lagrange.mode.Placement;

/**
 * Part B of the lecture: points the user clicks, in order, and the smooth curve through them
 * refined by {@link Subdivision}; beside it, on request, the lecture's "other schemes": a J-spline,
 * a Catmull-Rom curve and the global polynomial. Each curve is computed again only after an edit it depends on, when
 * it is next asked for.
 */
public final class SubdivisionCurve implements Mode {

    public static final int DEFAULT_LEVELS = 3;
    /** A press this close to a point's centre, the radius of its disk, grabs the point. */
    public static final double GRAB_RADIUS = 10;
    private static final char BACKSPACE = '\b';
    private static final char DELETE = 127;
    /** Said when a click lands on the window's text, where no point may go. */
    static final String OUTSIDE = "click in the drawing area, not on the text, to add a point";
    /** Said when the global polynomial swings out of the drawing area: the lecture's lack of local control. */
    static final String SWINGS = "the global polynomial swings out: move one point and all of it moves";

    private final Area area;
    private final List<double[]> points = new ArrayList<>();
    private int levels = DEFAULT_LEVELS;
    private final Grab grab = new Grab();
    private String notice = "";

    private final CurveSettings settings = new CurveSettings();
    private final Curves curves;

    /** An empty curve whose points stay in a whole window of the given size in pixels. */
    public SubdivisionCurve(int width, int height) {
        this(Area.window(width, height));
    }

    /** An empty curve whose points stay inside {@code area}. */
    public SubdivisionCurve(Area area) {
        this.area = area;
        this.curves = new Curves(points, area, settings, levels);
    }

    /**
     * Opens a saved curve: its points, level and schemes, as the file gives them where the curve
     * can show them: a point off the stage is refused, one on the stage but outside the area is
     * moved in and {@link #message()} says so ({@link Placement}); a level outside
     * 0..{@link Subdivision#MAX_LEVELS}, an s outside -1..3, or the global polynomial shown
     * through more than {@link GlobalCurve#MOST_POINTS} points is refused. Returns "" or what
     * was refused; a refused state changes nothing. It applies what this curve holds; the
     * state's parametrization, J-spline and global curve are for the schemes that draw them.
     */
    public String restore(CurveState state) {
        if (state.levels() < 0 || state.levels() > Subdivision.MAX_LEVELS) {
            return "levels is " + state.levels() + ": the level of subdivision stays between 0 and "
                    + Subdivision.MAX_LEVELS;
        }
        if (state.global() && state.points().size() > GlobalCurve.MOST_POINTS) {
            return "global is true with " + state.points().size() + " points: the global polynomial goes through at most "
                    + GlobalCurve.MOST_POINTS;
        }
        String refused = state.jSpline().map(j -> CurveSettings.refusal(j.s())).orElse("");
        Placement placement = new Placement(area, "points");
        for (int i = 0; i < state.points().size() && refused.isEmpty(); i++) {
            refused = placement.refusal(i, state.points().get(i).x(), state.points().get(i).y());
        }
        if (!refused.isEmpty()) {
            return refused;
        }
        levels = state.levels();
        curves.levelsChanged(levels);
        settings.restore(Subdivision.Parametrization.valueOf(state.parametrization().toUpperCase(Locale.ROOT)),
                state.jSpline().map(CurveState.JSpline::s).orElse(settings.s()),
                state.jSpline().map(CurveState.JSpline::shown).orElse(settings.shows(Scheme.J_SPLINE)), state.global(),
                state.catmullRom());
        // last: an edit makes every curve out of date, for the new settings as for the new points
        edit(() -> {
            points.clear();
            for (int i = 0; i < state.points().size(); i++) {
                points.add(placement.place(i, state.points().get(i).x(), state.points().get(i).y()));
            }
        });
        notice = placement.note();
        return "";
    }

    @Override
    public String name() {
        return "curve by subdivision";
    }

    @Override
    public String help() {
        return "click: add   drag: move   r / R: level   BACKSPACE: remove last   SPACE: clear\n"
                + "u: t-values   j: J-spline   [ / ]: its s   c: Catmull-Rom   g: global polynomial";
    }

    @Override
    public void press(double x, double y) {
        notice = "";
        int grabbed = pointAt(x, y);
        if (grabbed < 0 && !area.contains(x, y, GRAB_RADIUS)) {
            notice = OUTSIDE;
            return;
        }
        if (grabbed < 0 && settings.shows(Scheme.GLOBAL) && points.size() >= GlobalCurve.MOST_POINTS) {
            notice = GlobalCurve.TOO_MANY;
            return;
        }
        if (grabbed < 0) {
            points.add(new double[] {area.clampX(x), area.clampY(y)});
            grabbed = points.size() - 1;
            curves.pointsChanged();
        }
        grab.take(grabbed, x, y, points.get(grabbed)[0], points.get(grabbed)[1]);
        curves.press();
    }

    @Override
    public void drag(double x, double y) {
        if (grab.isHeld()) {
            double[] p = points.get(grab.index());
            p[0] = area.clampX(grab.x(x)); // the point never leaves the area
            p[1] = area.clampY(grab.y(y));
            curves.pointMoved(grab.index());
        }
    }

    @Override
    public void release() {
        grab.end();
        curves.release();
    }

    @Override
    public void key(char key, double mouseX, double mouseY) {
        notice = "";
        switch (key) {
            case ' ' -> edit(points::clear);
            case BACKSPACE, DELETE -> {
                if (points.isEmpty()) {
                    notice = "no point to remove";
                } else {
                    edit(() -> points.remove(points.size() - 1));
                }
            }
            case 'r', 's' -> setLevels(levels - 1);
            case 'R', 'S' -> setLevels(levels + 1);
            default -> notice = CurveKeys.type(curves, settings, points.size(), key);
        }
    }

    private void edit(Runnable change) {
        change.run();
        release(); // the held point may be gone
        curves.pointsChanged();
    }

    private void setLevels(int wanted) {
        if (wanted < 0 || wanted > Subdivision.MAX_LEVELS) {
            notice = "the level of subdivision stays between 0 and " + Subdivision.MAX_LEVELS;
            return;
        }
        levels = wanted;
        curves.levelsChanged(levels);
    }

    /**
     * The lecture's refined curve, {@code (m - 1) 2^levels + 1} points for m clicked points
     * (consecutive equal clicks merged). The array is the model's own: read it, do not keep or
     * change it.
     */
    public double[][] refined() {
        return curves.points(Scheme.LECTURE);
    }

    /** Every curve this mode can draw, computed when asked for. */
    public Curves curves() {
        return curves;
    }

    /** Which curves are shown, with which t-values and s. */
    public CurveSettings settings() {
        return settings;
    }

    @Override
    public String message() {
        if (curves.globalJustLeft()) {
            notice = SWINGS;
        }
        if (!notice.isEmpty()) {
            return notice;
        }
        return points.size() < 2 ? "click in the window to add points; the curve goes through them in order" : "";
    }

    /** The topmost point whose disk holds (x, y), or -1. */
    private int pointAt(double x, double y) {
        for (int i = points.size() - 1; i >= 0; i--) {
            if (Math.hypot(points.get(i)[0] - x, points.get(i)[1] - y) <= GRAB_RADIUS) {
                return i;
            }
        }
        return -1;
    }

    public int size() {
        return points.size();
    }

    /** The point the mouse holds, or -1: while it is held, no other point moves. */
    public int held() {
        return grab.index();
    }

    public double x(int i) {
        return points.get(i)[0];
    }

    public double y(int i) {
        return points.get(i)[1];
    }

    public int levels() {
        return levels;
    }

    /** The t-value of each clicked point, with the lecture curve's t-values (chordal unless changed): O(m). */
    public double[] tValues() {
        return lagrange.TValues.of(points.toArray(new double[0][]), settings.parametrization());
    }
}
