package lagrange.view.curve;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.File;
import java.util.List;
import lagrange.Subdivision.Parametrization;
import lagrange.curve.CurveSettings;
import lagrange.curve.SubdivisionCurve;
import lagrange.mode.Area;
import lagrange.sketch.Sketch;
import lagrange.view.CurveStroke;
import lagrange.view.Geometry;
import lagrange.view.Header;
import lagrange.view.NumberedDisk;
import lagrange.view.Offscreen;
import lagrange.view.Opener;
import lagrange.view.OpenerTest;
import lagrange.view.View;
import lagrange.window.Layout;
import org.junit.jupiter.api.Test;

/**
 * The shipped example 7, opened as the user opens it: its uniform curve makes a loop at the short
 * edge, big enough to see and clear of every disk and its ring, and its chordal and centripetal
 * curves ('u', then 'u' again) do not cross themselves. All from the computed curve, not from pixels.
 */
class UniformLoopExampleTest {

    private static final File EXAMPLE = new File("data/examples/7-curve-uniform-loop.json");
    /**
     * Two disk diameters: the loop is as long as two disks side by side, so that at the default
     * window it reads as a loop of its own, not as a blot at a disk's rim.
     */
    private static final double LEAST_ACROSS = 2 * NumberedDisk.DIAMETER;
    /** The selected point's ring (the disk's radius and 5), and a stroke's width beyond it. */
    private static final double CLEARANCE = NumberedDisk.DIAMETER / 2 + 5 + CurveStroke.WEIGHT;

    /** The example's curve as the sketch holds it, at the file's level and t-values. */
    private static SubdivisionCurve opened() {
        SubdivisionCurve curve = new SubdivisionCurve(OpenerTest.area());
        List<View> views = List.of(new SubdivisionCurveView(curve, Offscreen.FONTS));
        Opener.Opened opened = new Opener(EXAMPLE.getParentFile(), new File("target/no-pictures"), views).open(EXAMPLE);
        assertEquals(0, opened.view(), opened.message());
        return curve;
    }

    /** The first crossing of two segments of the polyline that share no end: {i, j, x, y}, or null. */
    private static double[] firstCrossing(double[][] line) {
        for (int i = 0; i + 1 < line.length; i++) {
            for (int j = i + 2; j + 1 < line.length; j++) {
                double[] at = crossing(line[i], line[i + 1], line[j], line[j + 1]);
                if (at != null) {
                    return new double[] {i, j, at[0], at[1]};
                }
            }
        }
        return null;
    }

    /** Where the segments a-b and p-q meet, or null. */
    private static double[] crossing(double[] a, double[] b, double[] p, double[] q) {
        double rx = b[0] - a[0];
        double ry = b[1] - a[1];
        double sx = q[0] - p[0];
        double sy = q[1] - p[1];
        double denominator = rx * sy - ry * sx;
        if (denominator == 0) {
            return null;
        }
        double alongAb = ((p[0] - a[0]) * sy - (p[1] - a[1]) * sx) / denominator;
        double alongPq = ((p[0] - a[0]) * ry - (p[1] - a[1]) * rx) / denominator;
        if (alongAb < 0 || alongAb > 1 || alongPq < 0 || alongPq > 1) {
            return null;
        }
        return new double[] {a[0] + alongAb * rx, a[1] + alongAb * ry};
    }

    /** The closed part of the polyline between the crossing's two segments: the crossing, the points between, the crossing. */
    private static double[][] loop(double[][] line, double[] crossing) {
        int first = (int) crossing[0];
        int last = (int) crossing[1];
        double[] at = {crossing[2], crossing[3]};
        double[][] loop = new double[last - first + 2][];
        loop[0] = at;
        for (int k = first + 1; k <= last; k++) {
            loop[k - first] = line[k];
        }
        loop[loop.length - 1] = at;
        return loop;
    }

    private static double across(double[][] loop) {
        double most = 0;
        for (double[] a : loop) {
            for (double[] b : loop) {
                most = Math.max(most, Math.hypot(a[0] - b[0], a[1] - b[1]));
            }
        }
        return most;
    }


    @Test
    void theUniformCurveLoopsAtTheShortEdgeBigAndClearOfTheDisks() {
        SubdivisionCurve curve = opened();
        assertEquals(Parametrization.UNIFORM, curve.settings().parametrization(), "the file's t-values");
        double[][] line = curve.refined();
        double[] crossing = firstCrossing(line);
        assertNotNull(crossing, "the uniform curve crosses itself");
        int step = 1 << curve.levels();
        assertEquals((int) crossing[0] / step, (int) crossing[1] / step, "the loop lies within one edge");
        int edge = (int) crossing[0] / step;
        double shortEdge = Math.hypot(curve.x(edge + 1) - curve.x(edge), curve.y(edge + 1) - curve.y(edge));
        for (int i = 0; i + 1 < curve.size(); i++) {
            double length = Math.hypot(curve.x(i + 1) - curve.x(i), curve.y(i + 1) - curve.y(i));
            assertTrue(i == edge || length > shortEdge, "the loop's edge " + edge + " is the short one, not " + i);
        }
        double[][] loop = loop(line, crossing);
        assertTrue(across(loop) >= LEAST_ACROSS, "the loop is " + across(loop) + " across");
        Area drawing = Header.freeArea(Layout.STAGE, Layout.STAGE, CurveStroke.WEIGHT);
        for (double[] p : loop) {
            assertTrue(drawing.contains(p[0], p[1], 0), "in the drawing area: " + p[0] + ", " + p[1]);
        }
        for (int i = 0; i < curve.size(); i++) {
            double[] centre = {curve.x(i), curve.y(i)};
            for (int k = 1; k < loop.length; k++) {
                double distance = Geometry.toSegment(centre, loop[k - 1], loop[k]);
                assertTrue(distance >= CLEARANCE, "the loop keeps clear of disk " + i + ": " + distance);
            }
        }
    }

    @Test
    void theChordalAndCentripetalCurvesDoNotCrossThemselves() {
        SubdivisionCurve curve = opened();
        for (Parametrization wanted : new Parametrization[] {Parametrization.CHORDAL, Parametrization.CENTRIPETAL}) {
            curve.key('u', 0, 0);
            assertEquals(wanted, curve.settings().parametrization());
            assertNull(firstCrossing(curve.refined()), CurveSettings.name(wanted) + " t-values: no loop");
        }
    }
}
