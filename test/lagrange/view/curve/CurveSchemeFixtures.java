package lagrange.view.curve;

import lagrange.curve.Curves;
import lagrange.curve.Scheme;
import lagrange.curve.SubdivisionCurve;
import lagrange.view.CurveStroke;
import lagrange.view.Geometry;
import lagrange.view.Header;
import lagrange.view.NumberedDisk;
import lagrange.view.Offscreen;
import lagrange.window.Layout;
import processing.core.PGraphics;

/** The points the curve mode's scheme views are tested with, and where on a render a curve can be checked. */
final class CurveSchemeFixtures {

    static final int[][] CLICKS = {{80, 470}, {150, 220}, {260, 330}, {360, 150}, {470, 300}, {540, 480}};
    /** Six points with one short edge, as the example 7-curve-uniform-loop.json: uniform t loops there. */
    static final int[][] SHORT_EDGE = {{200, 300}, {590, 135}, {64, 319}, {76, 331}, {590, 515}, {200, 350}};
    /** Farther than this from every other curve, a curve's pixel can only be its own colour. */
    static final double APART = 6;

    private CurveSchemeFixtures() {
    }

    static SubdivisionCurve curveThrough(int[][] clicks, String keys) {
        SubdivisionCurve curve = new SubdivisionCurve(Layout.STAGE, Layout.STAGE);
        for (int[] c : clicks) {
            curve.press(c[0], c[1]);
            curve.release();
        }
        for (char key : keys.toCharArray()) {
            curve.key(key, 0, 0);
        }
        return curve;
    }

    /** How many of a curve's points, away from the disks, the legend and the other curves, show its colour. */
    static int[] pointsInColour(PGraphics g, SubdivisionCurve curve, Scheme scheme, int colour) {
        Curves curves = curve.curves();
        int checked = 0;
        int seen = 0;
        double[][] points = curves.points(scheme);
        for (int k = 1; k < points.length; k += 3) {
            int x = (int) Math.round(points[k][0]);
            int y = (int) Math.round(points[k][1]);
            if (x < 0 || !inDrawingArea(y) || x >= Layout.STAGE || nearADisk(x, y) || inLegend(x, y)
                    || nearAnother(curve, scheme, points[k])) {
                continue;
            }
            checked++;
            if (Offscreen.near(g, x, y, 1, colour)) {
                seen++;
            }
        }
        return new int[] {seen, checked};
    }

    /** Between the header's bands, with a stroke's width to spare: where the curves are drawn. */
    private static boolean inDrawingArea(int y) {
        return y >= Header.TOP_BAND + CurveStroke.WEIGHT && y < Layout.STAGE - Header.BOTTOM_BAND - CurveStroke.WEIGHT;
    }

    static boolean nearADisk(int x, int y) {
        for (int[][] clicks : new int[][][] {CLICKS, SHORT_EDGE}) {
            for (int[] c : clicks) {
                if (Math.hypot(c[0] - x, c[1] - y) < NumberedDisk.DIAMETER) {
                    return true;
                }
            }
        }
        return false;
    }

    /** The legend is in the column, off the stage: it covers no curve. */
    static boolean inLegend(int x, int y) {
        return false;
    }

    /** Whether p lies near another curve that {@code curve} shows. */
    static boolean nearAnother(SubdivisionCurve curve, Scheme scheme, double[] p) {
        for (Scheme other : Scheme.values()) {
            if (other != scheme && curve.settings().shows(other)) {
                double[][] drawn = curve.curves().points(other);
                for (int k = 1; k < drawn.length; k++) {
                    if (Geometry.toSegment(p, drawn[k - 1], drawn[k]) < APART) {
                        return true;
                    }
                }
            }
        }
        return false;
    }
}
