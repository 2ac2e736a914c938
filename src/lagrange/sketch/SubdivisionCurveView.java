package lagrange.sketch;

import lagrange.Mode;
import lagrange.Subdivision;
import lagrange.SubdivisionCurve;
import processing.core.PConstants;
import processing.core.PGraphics;
import processing.data.JSONArray;
import processing.data.JSONObject;

/** Draws Part B: the clicked points as numbered disks, their thin control polygon, the thick curve. */
final class SubdivisionCurveView implements View {

    static final int CURVE_COLOUR = 0xFF1040C0;
    static final int POLYGON_COLOUR = 0xFFB8B8B8;
    static final float DISK_DIAMETER = 20;
    private static final float CURVE_WEIGHT = 3;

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

        g.stroke(CURVE_COLOUR);
        g.strokeWeight(CURVE_WEIGHT);
        g.beginShape();
        for (double[] p : curve.refined()) {
            g.vertex((float) p[0], (float) p[1]);
        }
        g.endShape();

        g.textFont(fonts.text);
        g.textAlign(PConstants.CENTER, PConstants.CENTER);
        g.strokeWeight(1.5f);
        for (int i = 0; i < curve.size(); i++) {
            float x = (float) curve.x(i);
            float y = (float) curve.y(i);
            g.stroke(0);
            g.fill(255);
            g.ellipse(x, y, DISK_DIAMETER, DISK_DIAMETER);
            g.fill(0);
            g.text(i, x, y - 1);
        }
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
