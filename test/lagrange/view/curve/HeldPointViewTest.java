package lagrange.view.curve;

import static lagrange.view.curve.CurveSchemeFixtures.APART;
import static lagrange.view.curve.CurveSchemeFixtures.SHORT_EDGE;
import static lagrange.view.curve.CurveSchemeFixtures.curveThrough;
import static lagrange.view.curve.CurveSchemeFixtures.inLegend;
import static lagrange.view.curve.CurveSchemeFixtures.nearADisk;
import static lagrange.view.curve.CurveSchemeFixtures.nearAnother;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import lagrange.curve.Curves;
import lagrange.curve.Scheme;
import lagrange.curve.SubdivisionCurve;
import lagrange.view.CurveStroke;
import lagrange.view.Geometry;
import lagrange.view.Offscreen;
import org.junit.jupiter.api.Test;
import processing.core.PGraphics;

/** Offscreen renders while a point is held: what did not move faded, what moved in full colour, the polygon's edges following. */
class HeldPointViewTest {

    /** Twelve points zigzagging across the window, its edges long enough that a drag of point 6 leaves edges 0 and 10 still. */
    private static int[][] zigzag() {
        int[][] zigzag = new int[12][];
        for (int i = 0; i < zigzag.length; i++) {
            zigzag[i] = new int[] {40 + 46 * i, i % 2 == 0 ? 250 : 400};
        }
        return zigzag;
    }

    @Test
    void whileAPointIsHeldWhatDidNotMoveIsFadedAndWhatMovedIsInFullColour() {
        int[][] zigzag = zigzag();
        SubdivisionCurve curve = curveThrough(zigzag, "");
        SubdivisionCurveView view = new SubdivisionCurveView(curve, Offscreen.FONTS);
        curve.press(zigzag[6][0], zigzag[6][1]);
        curve.drag(zigzag[6][0], zigzag[6][1] - 60);
        PGraphics g = Offscreen.render(view);
        double[][] points = curve.refined();
        int step = curve.curves().step(Scheme.LECTURE);
        int faded = CurveStroke.faded(SubdivisionCurveView.CURVE_COLOUR);
        int pale = onWhite(faded);
        double[] far = points[step / 2];
        double[] near = points[6 * step - step / 2];
        assertTrue(Offscreen.near(g, (int) Math.round(far[0]), (int) Math.round(far[1]), 1, pale),
                "edge 0, four edges away, did not move: faded");
        assertFalse(Offscreen.near(g, (int) Math.round(far[0]), (int) Math.round(far[1]), 1,
                SubdivisionCurveView.CURVE_COLOUR), "not in full colour");
        assertTrue(Offscreen.near(g, (int) Math.round(near[0]), (int) Math.round(near[1]), 1,
                SubdivisionCurveView.CURVE_COLOUR), "beside the dragged point, in full colour");
        // the ghost: where the curve was at the press, beside the dragged point, faded
        double[] was = curve.curves().atPress(Scheme.LECTURE)[6 * step];
        assertTrue(Offscreen.near(g, (int) Math.round(was[0]), (int) Math.round(was[1]) + 12, 12, pale),
                "the ghost of the press-time curve near the point's old place");
        curve.release();
        PGraphics after = Offscreen.render(view);
        assertTrue(Offscreen.near(after, (int) Math.round(far[0]), (int) Math.round(far[1]), 1,
                SubdivisionCurveView.CURVE_COLOUR), "let go, all in full colour again");
        assertFalse(Offscreen.near(after, (int) Math.round(was[0]), (int) Math.round(was[1]), 1, pale),
                "let go, no ghost");

        // the press-time curve is drawn once per press: the next press must show its own
        curve.press(zigzag[2][0], zigzag[2][1]);
        curve.drag(zigzag[2][0], zigzag[2][1] - 60);
        PGraphics second = Offscreen.render(view);
        assertFalse(Offscreen.near(second, (int) Math.round(was[0]), (int) Math.round(was[1]), 1, pale),
                "the first press's ghost is gone");
        double[] stillNear = curve.refined()[6 * step - step / 2];
        assertTrue(Offscreen.near(second, (int) Math.round(stillNear[0]), (int) Math.round(stillNear[1]), 1, pale),
                "beside point 6, which the second drag did not move, faded");
        assertFalse(Offscreen.near(second, (int) Math.round(stillNear[0]), (int) Math.round(stillNear[1]), 1,
                SubdivisionCurveView.CURVE_COLOUR), "and not in full colour");
        double[] nearTwo = curve.refined()[2 * step + step / 2];
        assertTrue(Offscreen.near(second, (int) Math.round(nearTwo[0]), (int) Math.round(nearTwo[1]), 1,
                SubdivisionCurveView.CURVE_COLOUR), "beside point 2, dragged now, in full colour");
    }

    /** As the other curves: while a point is held, Catmull-Rom's part that did not move is faded, the rest in full colour. */
    @Test
    void whileAPointIsHeldCatmullRomShowsWhatMoved() {
        SubdivisionCurve curve = curveThrough(SHORT_EDGE, "cuuRRR");
        SubdivisionCurveView view = new SubdivisionCurveView(curve, Offscreen.FONTS);
        curve.press(SHORT_EDGE[5][0], SHORT_EDGE[5][1]);
        curve.drag(SHORT_EDGE[5][0], SHORT_EDGE[5][1] + 150);
        PGraphics g = Offscreen.render(view);
        Curves curves = curve.curves();
        double[][] points = curves.points(Scheme.CATMULL_ROM);
        int step = curves.step(Scheme.CATMULL_ROM);
        int full = SubdivisionCurveView.CATMULL_ROM_COLOUR;
        int pale = onWhite(CurveStroke.faded(full));
        int[] checked = new int[2];
        for (int k = 1; k < points.length; k += 2) {
            double[] p = points[k];
            int x = (int) Math.round(p[0]);
            int y = (int) Math.round(p[1]);
            boolean moved = curves.moved(Scheme.CATMULL_ROM, k);
            assertEquals(k > 3 * step, moved, "sample " + k + ": only the segments from point 3 on move");
            if (nearADisk(x, y) || inLegend(x, y) || nearAnother(curve, Scheme.CATMULL_ROM, p)
                    || toCurve(p, curves.atPress(Scheme.LECTURE)) < APART) {
                continue;
            }
            checked[moved ? 1 : 0]++;
            assertTrue(Offscreen.near(g, x, y, 1, moved ? full : pale), "sample " + k + (moved ? " in full colour" : " faded"));
            assertFalse(!moved && Offscreen.near(g, x, y, 1, full), "sample " + k + " not in full colour");
        }
        assertTrue(checked[0] > 5 && checked[1] > 5, "enough samples of each kind: " + checked[0] + ", " + checked[1]);
    }

    private static double toCurve(double[] p, double[][] curve) {
        double distance = Double.POSITIVE_INFINITY;
        for (int k = 1; k < curve.length; k++) {
            distance = Math.min(distance, Geometry.toSegment(p, curve[k - 1], curve[k]));
        }
        return distance;
    }

    @Test
    void whileAPointIsHeldItsPolygonEdgesFollowItAndTheOthersStay() {
        int[][] zigzag = zigzag();
        SubdivisionCurve curve = curveThrough(zigzag, "");
        SubdivisionCurveView view = new SubdivisionCurveView(curve, Offscreen.FONTS);
        curve.press(zigzag[6][0], zigzag[6][1]);
        Offscreen.render(view); // the frame of the press draws the layer, with what stays while the point is held
        curve.drag(zigzag[6][0] + 20, zigzag[6][1] - 100);
        PGraphics g = Offscreen.render(view);
        double[][] now = clicked(curve);
        double[][] before = java.util.Arrays.stream(zigzag).map(c -> new double[] {c[0], c[1]}).toArray(double[][]::new);
        double[][][] curves = {curve.refined(), curve.curves().atPress(Scheme.LECTURE)};
        for (int edge : new int[] {5, 6}) {
            double[] p = offTheCurves(now[edge], now[edge + 1], curves, 4);
            assertTrue(Offscreen.near(g, (int) Math.round(p[0]), (int) Math.round(p[1]), 1, SubdivisionCurveView.POLYGON_COLOUR),
                    "edge " + edge + " of the held point, where it is now");
            // away from the curves and from the polygon as it is now, which shares an end with it
            double[] old = offTheCurves(before[edge], before[edge + 1], new double[][][] {curves[0], curves[1], now}, 2);
            assertFalse(Offscreen.near(g, (int) Math.round(old[0]), (int) Math.round(old[1]), 1,
                    SubdivisionCurveView.POLYGON_COLOUR), "edge " + edge + " is not left where it was");
        }
        for (int edge : new int[] {0, 1, 9, 10}) {
            double[] p = offTheCurves(now[edge], now[edge + 1], curves, 4);
            // the ones between lie along the curves, too near them to tell the grey
            assertTrue(Offscreen.near(g, (int) Math.round(p[0]), (int) Math.round(p[1]), 1, SubdivisionCurveView.POLYGON_COLOUR),
                    "edge " + edge + ", away from the held point");
        }
    }

    private static double[][] clicked(SubdivisionCurve curve) {
        double[][] points = new double[curve.size()][];
        for (int i = 0; i < points.length; i++) {
            points[i] = new double[] {curve.x(i), curve.y(i)};
        }
        return points;
    }

    /** The place on the segment a-b, away from its ends' disks, farthest from the given curves, at least {@code apart}. */
    private static double[] offTheCurves(double[] a, double[] b, double[][][] curves, double apart) {
        double[] best = null;
        double bestDistance = -1;
        for (double f = 0.2; f <= 0.8; f += 0.02) {
            double[] p = {a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1])};
            double distance = Double.POSITIVE_INFINITY;
            for (double[][] drawn : curves) {
                for (int k = 1; k < drawn.length; k++) {
                    distance = Math.min(distance, Geometry.toSegment(p, drawn[k - 1], drawn[k]));
                }
            }
            if (distance > bestDistance) {
                bestDistance = distance;
                best = p;
            }
        }
        assertTrue(bestDistance >= apart, "a place on the polygon off the curves: " + bestDistance);
        return best;
    }

    /** The opaque colour a translucent one gives drawn once on white. */
    private static int onWhite(int argb) {
        double alpha = (argb >>> 24) / 255.0;
        int opaque = 0xFF000000;
        for (int shift = 0; shift <= 16; shift += 8) {
            int channel = argb >> shift & 0xFF;
            opaque |= (int) Math.round(alpha * channel + (1 - alpha) * 255) << shift;
        }
        return opaque;
    }
}
