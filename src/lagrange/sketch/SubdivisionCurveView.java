package lagrange.sketch;

import lagrange.Subdivision;
import lagrange.curve.Polyline;
import lagrange.curve.SubdivisionCurve;
import lagrange.mode.Mode;
import processing.core.PGraphics;
import processing.data.JSONArray;
import processing.data.JSONObject;

/** Draws Part B: the clicked points as numbered disks, their thin control polygon, the thick curve. */
final class SubdivisionCurveView implements View {

    static final int CURVE_COLOUR = 0xFF1040C0;
    static final int POLYGON_COLOUR = 0xFFB8B8B8;
    private static final float CURVE_WEIGHT = 3;
    /** Pixels a left-out refined point may stray from the drawn chord: invisible under the stroke. */
    private static final double TOLERANCE = 0.25;
    /** The most refined steps one drawn chord replaces, which bounds the cost of finding it. */
    private static final int MAX_RUN = 16;

    private final SubdivisionCurve curve;
    private final Fonts fonts;
    /** The refined curve whose points the first {@code vertices} of {@code kept} index. */
    private double[][] drawnCurve;
    private int[] kept = new int[0];
    private int vertices;

    SubdivisionCurveView(SubdivisionCurve curve, Fonts fonts) {
        this.curve = curve;
        this.fonts = fonts;
    }

    @Override
    public Mode mode() {
        return curve;
    }

    @Override
    public void draw(PGraphics g) {
        g.noFill();
        g.stroke(POLYGON_COLOUR);
        g.strokeWeight(1);
        g.beginShape();
        for (int i = 0; i < curve.size(); i++) {
            g.vertex((float) curve.x(i), (float) curve.y(i));
        }
        g.endShape();

        drawCurve(g, curve.refined());

        g.textFont(fonts.text);
        for (int i = 0; i < curve.size(); i++) {
            NumberedDisk.draw(g, curve.x(i), curve.y(i), i);
        }
    }

    /**
     * The refined curve through the vertices {@link Polyline#simplify} keeps: Java2D's cost grows
     * with the vertices it strokes, and at high levels most of them lie on a straight chord to
     * well within a pixel. They are found again only when the curve is refined again.
     */
    private void drawCurve(PGraphics g, double[][] refined) {
        if (refined != drawnCurve) {
            drawnCurve = refined;
            if (kept.length < refined.length) {
                kept = new int[refined.length];
            }
            vertices = Polyline.simplify(refined, 1 << curve.levels(), TOLERANCE, MAX_RUN, kept);
        }
        g.noFill();
        g.stroke(CURVE_COLOUR);
        g.strokeWeight(CURVE_WEIGHT);
        g.beginShape();
        for (int k = 0; k < vertices; k++) {
            double[] p = refined[kept[k]];
            g.vertex((float) p[0], (float) p[1]);
        }
        g.endShape();
    }

    @Override
    public String status() {
        int onCurve = curve.refined().length;
        // refine merges a point dragged exactly onto its neighbour: say so, or the count puzzles
        int distinct = onCurve == 0 ? 0 : (onCurve - 1 >> curve.levels()) + 1;
        String merged = distinct < curve.size() ? " (" + (curve.size() - distinct) + " on its neighbour, merged)" : "";
        return "subdivision level: " + curve.levels() + " of " + Subdivision.MAX_LEVELS
                + "   " + curve.size() + " points" + merged + ", " + onCurve + " on the curve";
    }

    @Override
    public JSONObject snapshot() {
        JSONArray points = new JSONArray();
        for (int i = 0; i < curve.size(); i++) {
            points.append(new JSONObject().setDouble("x", curve.x(i)).setDouble("y", curve.y(i)));
        }
        return new JSONObject()
                .setInt("format", lagrange.files.SnapshotReader.FORMAT)
                .setString("mode", curve.name())
                .setJSONArray("points", points)
                .setInt("levels", curve.levels());
    }
}
