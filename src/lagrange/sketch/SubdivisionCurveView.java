package lagrange.sketch;

import lagrange.Mode;
import lagrange.Subdivision;
import lagrange.SubdivisionCurve;
import processing.core.PGraphics;
import processing.data.JSONArray;
import processing.data.JSONObject;

/** Draws Part B: the clicked points as numbered disks, their thin control polygon, the thick curve. */
final class SubdivisionCurveView implements View {

    static final int CURVE_COLOUR = 0xFF1040C0;
    static final int POLYGON_COLOUR = 0xFFB8B8B8;
    private static final float CURVE_WEIGHT = 3;
    /**
     * Pixels between drawn vertices: a chord of c pixels strays c^2 / 8R from a curve bending
     * with radius R, under 0.2 pixel for R of 6 pixels or more.
     */
    private static final double MIN_STEP = 3;

    private final SubdivisionCurve curve;
    private final Fonts fonts;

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
     * The refined points, leaving out each within {@link #MIN_STEP} of the last one drawn, but
     * never a clicked point (every 2^levels-th): Java2D's cost grows with the vertices stroked,
     * and at high levels most steps are a fraction of a pixel.
     */
    private void drawCurve(PGraphics g, double[][] refined) {
        int spacing = 1 << curve.levels();
        g.noFill();
        g.stroke(CURVE_COLOUR);
        g.strokeWeight(CURVE_WEIGHT);
        g.beginShape();
        double lastX = Double.NaN;
        double lastY = Double.NaN;
        for (int k = 0; k < refined.length; k++) {
            double x = refined[k][0];
            double y = refined[k][1];
            if (k % spacing == 0 || Math.hypot(x - lastX, y - lastY) >= MIN_STEP) {
                g.vertex((float) x, (float) y);
                lastX = x;
                lastY = y;
            }
        }
        g.endShape();
    }

    @Override
    public String status() {
        return "rounds of subdivision: " + curve.levels() + " of " + Subdivision.MAX_LEVELS
                + "   " + curve.size() + " points, " + curve.refined().length + " on the curve";
    }

    @Override
    public JSONObject snapshot() {
        JSONArray points = new JSONArray();
        for (int i = 0; i < curve.size(); i++) {
            points.append(new JSONObject().setDouble("x", curve.x(i)).setDouble("y", curve.y(i)));
        }
        return new JSONObject()
                .setString("mode", curve.name())
                .setJSONArray("points", points)
                .setInt("levels", curve.levels());
    }
}
