package lagrange.view.curve;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import lagrange.curve.Curves;
import lagrange.curve.Scheme;
import lagrange.curve.SubdivisionCurve;
import lagrange.files.Json;
import lagrange.sketch.Pixels;
import lagrange.sketch.Sketch;
import lagrange.view.Column;
import lagrange.view.CurveStroke;
import lagrange.view.Geometry;
import lagrange.view.Header;
import lagrange.view.NumberedDisk;
import lagrange.view.Offscreen;
import lagrange.window.Layout;
import org.junit.jupiter.api.Test;
import processing.core.PGraphics;
import processing.data.JSONObject;

/** Offscreen renders of the curve mode's four curves, their legend, and the moved parts of a drag. */
class SubdivisionCurveSchemesViewTest {

    private static final int[][] CLICKS = {{80, 470}, {150, 220}, {260, 330}, {360, 150}, {470, 300}, {540, 480}};
    /** Six points with one short edge, as the example 7-curve-uniform-loop.json: uniform t loops there. */
    private static final int[][] SHORT_EDGE = {{200, 300}, {590, 135}, {64, 319}, {76, 331}, {590, 515}, {200, 350}};
    /** Farther than this from every other curve, a curve's pixel can only be its own colour. */
    private static final double APART = 6;

    private static SubdivisionCurve curveThrough(int[][] clicks, String keys) {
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
    private static int[] pointsInColour(PGraphics g, SubdivisionCurve curve, Scheme scheme, int colour) {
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

    private static boolean nearADisk(int x, int y) {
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
    private static boolean inLegend(int x, int y) {
        return false;
    }

    /** Whether p lies near another curve that {@code curve} shows. */
    private static boolean nearAnother(SubdivisionCurve curve, Scheme scheme, double[] p) {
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

    @Test
    void eachCurveIsDrawnInItsColourWhereItsPointsAre() {
        SubdivisionCurve curve = curveThrough(CLICKS, "jgRR");
        PGraphics g = Offscreen.render(new SubdivisionCurveView(curve, Offscreen.FONTS));
        for (Scheme scheme : new Scheme[] {Scheme.LECTURE, Scheme.J_SPLINE, Scheme.GLOBAL}) {
            int[] seen = pointsInColour(g, curve, scheme, SubdivisionCurveView.colour(scheme));
            assertTrue(seen[1] > 10, scheme + ": enough points apart from the others to check: " + seen[1]);
            assertEquals(seen[1], seen[0], scheme + " in its colour");
        }
    }

    /**
     * Catmull-Rom keeps close to the lecture's chordal curve (both interpolate, both cubic-like):
     * beside the lecture's uniform curve, which loops at the short edge, there is room to see it.
     */
    @Test
    void theCatmullRomCurveIsDrawnInItsColourWhereItsPointsAre() {
        SubdivisionCurve curve = curveThrough(SHORT_EDGE, "cuuRRR");
        PGraphics g = Offscreen.render(new SubdivisionCurveView(curve, Offscreen.FONTS));
        int[] seen = pointsInColour(g, curve, Scheme.CATMULL_ROM, SubdivisionCurveView.CATMULL_ROM_COLOUR);
        assertTrue(seen[1] > 10, "enough points apart from the lecture's curve to check: " + seen[1]);
        assertEquals(seen[1], seen[0], "Catmull-Rom in its colour");
    }

    @Test
    void theCurvesAreClippedToTheDrawingAreaBetweenTheHeadersBands() {
        // six points give a global polynomial that swings up under the top band; upside down,
        // down under the bottom one
        int[][] upsideDown = java.util.Arrays.stream(CLICKS).map(c -> new int[] {c[0], 640 - c[1]}).toArray(int[][]::new);
        SubdivisionCurve up = curveThrough(CLICKS, "g");
        SubdivisionCurve down = curveThrough(upsideDown, "g");
        assertTrue(java.util.Arrays.stream(up.curves().points(Scheme.GLOBAL)).anyMatch(p -> p[1] < Header.TOP_BAND / 2),
                "the global polynomial goes under the top band");
        assertTrue(java.util.Arrays.stream(down.curves().points(Scheme.GLOBAL))
                .anyMatch(p -> p[0] > 0 && p[0] < Layout.STAGE && p[1] > Layout.STAGE - Header.BOTTOM_BAND / 2),
                "upside down, under the bottom band");
        // the clip reaches a stroke's width into each band, and the stroke half its width beyond that
        int reach = (int) (2 * CurveStroke.WEIGHT);
        PGraphics g = Offscreen.render(new SubdivisionCurveView(up, Offscreen.FONTS));
        assertEquals(0, colourInRows(g, 0, Header.TOP_BAND - reach, SubdivisionCurveView.GLOBAL_COLOUR),
                "nothing under the top band");
        int[] seen = pointsInColour(g, up, Scheme.GLOBAL, SubdivisionCurveView.GLOBAL_COLOUR);
        assertTrue(seen[0] > 10, "but drawn between the bands: " + seen[0]);
        PGraphics upsideDownDrawn = Offscreen.render(new SubdivisionCurveView(down, Offscreen.FONTS));
        assertEquals(0, colourInRows(upsideDownDrawn, Layout.STAGE - Header.BOTTOM_BAND + reach, Layout.STAGE,
                SubdivisionCurveView.GLOBAL_COLOUR), "nothing under the bottom band");
    }

    @Test
    void hiddenCurvesAreNotDrawn() {
        SubdivisionCurve shown = curveThrough(CLICKS, "jgcRR");
        SubdivisionCurve curve = curveThrough(CLICKS, "RR");
        PGraphics g = Offscreen.render(new SubdivisionCurveView(curve, Offscreen.FONTS));
        for (Scheme scheme : new Scheme[] {Scheme.J_SPLINE, Scheme.GLOBAL, Scheme.CATMULL_ROM}) {
            int[] seen = pointsInColour(g, shown, scheme, SubdivisionCurveView.colour(scheme));
            assertEquals(0, seen[0], scheme + " hidden");
        }
    }

    @Test
    void theColoursDifferEnoughToTellTheCurvesApart() {
        int[] colours = {SubdivisionCurveView.CURVE_COLOUR, SubdivisionCurveView.J_SPLINE_COLOUR,
            SubdivisionCurveView.GLOBAL_COLOUR, SubdivisionCurveView.CATMULL_ROM_COLOUR, Header.MESSAGE_COLOUR,
            NumberedDisk.SELECTED_COLOUR};
        for (int a = 0; a < 4; a++) {
            for (int b = a + 1; b < colours.length; b++) {
                assertFalse(Pixels.close(colours[a], colours[b], Pixels.TOLERANCE), a + " and " + b);
            }
        }
    }

    @Test
    void theLegendNamesEachCurveShownInItsColour() {
        SubdivisionCurve curve = curveThrough(CLICKS, "jgc]]");
        assertEquals(java.util.List.of("Neville subdivision, chordal t", "J-spline s = 1: cubic B-spline",
                "Catmull-Rom, centripetal t", "global polynomial, chordal t"), CurveLegend.labels(curve.settings()));
        // in the band below the stage of the square window, and in the column of a wide one
        for (int[] window : new int[][] {{600, 600}, {1280, 720}}) {
            SubdivisionCurveView view = new SubdivisionCurveView(curve, Offscreen.FONTS);
            PGraphics g = Offscreen.frame(view, window[0], window[1]);
            lagrange.window.Layout layout = Offscreen.layout(view, window[0], window[1]);
            Scheme[] order = Scheme.values();
            float inner = (float) layout.columnWidth() - 2 * Column.GAP;
            int columns = CurveLegend.columns(inner);
            assertEquals(window[0] == 600 ? 2 : 1, columns, "two entries a row below the stage, one beside it");
            double entry = inner / columns;
            for (int line = 0; line < order.length; line++) {
                int colour = SubdivisionCurveView.colour(order[line]);
                double columnY = Column.GAP + CurveLegend.LINE * (line / columns) + CurveLegend.LINE / 2.0 + 3;
                int y = (int) Math.round(layout.columnY() + layout.columnScale() * columnY);
                double cell = Column.GAP + entry * (line % columns);
                int left = (int) (layout.columnX() + layout.columnScale() * cell);
                int right = (int) (layout.columnX() + layout.columnScale() * (cell + entry));
                assertTrue(colourInRow(g, y, left, right, colour) > 20, "legend entry " + line + " in the colour of "
                        + order[line] + " in a window of " + window[0] + " x " + window[1]);
            }
        }
        curve.key('u', 0, 0);
        curve.key('g', 0, 0);
        curve.key('c', 0, 0);
        assertEquals(java.util.List.of("Neville subdivision, centripetal t", "J-spline s = 1: cubic B-spline"),
                CurveLegend.labels(curve.settings()));
        curve.key(']', 0, 0);
        assertEquals("J-spline s = 1.25", CurveLegend.label(Scheme.J_SPLINE, curve.settings()), "no name");
    }

    private static int colourInRows(PGraphics g, int fromY, int toY, int colour) {
        int count = 0;
        for (int y = fromY; y < toY; y++) {
            for (int x = 0; x < Layout.STAGE; x++) {
                if (Pixels.close(Offscreen.pixel(g, x, y), colour, Pixels.LOSSLESS_TOLERANCE)) {
                    count++;
                }
            }
        }
        return count;
    }

    private static int colourInRow(PGraphics g, int y, int from, int to, int colour) {
        int count = 0;
        for (int x = from; x < to; x++) {
            for (int dy = -3; dy <= 3; dy++) {
                if (Pixels.close(Offscreen.pixel(g, x, y + dy), colour, Pixels.LOSSLESS_TOLERANCE)) {
                    count++;
                    break;
                }
            }
        }
        return count;
    }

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

    @Test
    void theSnapshotHoldsTheSchemes() {
        SubdivisionCurve curve = curveThrough(CLICKS, "uj]");
        JSONObject json = JSONObject.parse(new SubdivisionCurveView(curve, Offscreen.FONTS).snapshot().toString());
        assertEquals("centripetal", json.getString("parametrization"));
        assertTrue(json.getJSONObject("jSpline").getBoolean("shown"));
        assertEquals(0.75, json.getJSONObject("jSpline").getDouble("s"));
        assertFalse(json.getBoolean("global"));
        assertFalse(json.hasKey("catmullRom"), "hidden: absent");
        curve.key('c', 0, 0);
        assertTrue(JSONObject.parse(new SubdivisionCurveView(curve, Offscreen.FONTS).snapshot().toString()).getBoolean("catmullRom"), "shown: true");
        curve.key('u', 0, 0);
        curve.key('j', 0, 0);
        curve.key('g', 0, 0);
        json = JSONObject.parse(new SubdivisionCurveView(curve, Offscreen.FONTS).snapshot().toString());
        assertEquals("uniform", json.getString("parametrization"));
        assertFalse(json.getJSONObject("jSpline").getBoolean("shown"));
        assertTrue(json.getBoolean("global"));
        curve.key('u', 0, 0);
        assertEquals("chordal", JSONObject.parse(new SubdivisionCurveView(curve, Offscreen.FONTS).snapshot().toString()).getString("parametrization"));
    }

    /** Snapped, read back and restored: Catmull-Rom shown again, and the same JSON. */
    @Test
    void catmullRomComesBackFromItsSnapshot() throws lagrange.files.ReadProblem {
        SubdivisionCurve curve = curveThrough(CLICKS, "c");
        lagrange.files.JsonObject json = new SubdivisionCurveView(curve, Offscreen.FONTS).snapshot();
        lagrange.files.Snapshot.Curve read = (lagrange.files.Snapshot.Curve) lagrange.files.SnapshotReader.read(
                Json.parse(json.toString()));
        SubdivisionCurve reopened = curveThrough(new int[0][], "");
        assertEquals("", reopened.restore(read.state()));
        assertTrue(reopened.settings().shows(Scheme.CATMULL_ROM));
        assertEquals(json.toString(), new SubdivisionCurveView(reopened, Offscreen.FONTS).snapshot().toString());
    }

}
