package lagrange.curve;

import java.util.List;
import java.util.Optional;

/**
 * What a saved curve holds, as a file gives it: read by {@code lagrange.files}, applied by
 * {@link SubdivisionCurve#restore}, which checks it by the curve's own rules.
 *
 * @param points the clicked points, in order
 * @param levels the level of subdivision
 * @param parametrization the t-values of the lecture's curve (issue 12): "chordal", "centripetal"
 *     or "uniform"; "chordal" in files from before there was a choice
 * @param jSpline the J-spline curve (issue 12), when the file says whether it is shown
 * @param global whether the global polynomial curve (issue 12) is shown
 * @param catmullRom whether the centripetal Catmull-Rom curve (issue 18) is shown
 */
public record CurveState(List<Point> points, int levels, String parametrization, Optional<JSpline> jSpline,
                         boolean global, boolean catmullRom) {

    /** One clicked point, in window pixels. */
    public record Point(double x, double y) {
    }

    /** Whether the J_s curve is shown, and its s. */
    public record JSpline(boolean shown, double s) {
    }

    public CurveState {
        points = List.copyOf(points);
    }

    /** A state from before issue 18: the Catmull-Rom curve hidden. */
    public CurveState(List<Point> points, int levels, String parametrization, Optional<JSpline> jSpline,
            boolean global) {
        this(points, levels, parametrization, jSpline, global, false);
    }
}
