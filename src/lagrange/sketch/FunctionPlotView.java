package lagrange.sketch;

import lagrange.Neville.Method;
import lagrange.mode.Mode;
import lagrange.plot.FunctionPlot;
import processing.core.PGraphics;
import processing.data.JSONArray;
import processing.data.JSONObject;

/** Draws Part A: the polynomial, red when recursive and green when iterative, and its constraints. */
final class FunctionPlotView implements View {

    static final int RECURSIVE_COLOUR = 0xFFE00000;
    static final int ITERATIVE_COLOUR = 0xFF00A000;
    private static final float CURVE_WEIGHT = 2.5f;

    private final FunctionPlot plot;
    private final Fonts fonts;

    FunctionPlotView(FunctionPlot plot, Fonts fonts) {
        this.plot = plot;
        this.fonts = fonts;
    }

    @Override
    public Mode mode() {
        return plot;
    }

    static int colour(Method method) {
        return method == Method.RECURSIVE ? RECURSIVE_COLOUR : ITERATIVE_COLOUR;
    }

    @Override
    public void draw(PGraphics g) {
        double[] curve = plot.curve();
        if (curve != null) {
            g.noFill();
            g.stroke(colour(plot.method()));
            g.strokeWeight(CURVE_WEIGHT);
            g.beginShape();
            for (int x = 0; x < curve.length; x++) {
                g.vertex(x, onCanvas(curve[x], g.height));
            }
            g.endShape();
        }
        drawConstraints(g);
    }

    @Override
    public String status() {
        String selected = plot.selected() < 0 ? "none (press a point or 0-9)" : Integer.toString(plot.selected());
        return "method: " + plot.method().label() + "   n = " + plot.n() + (plot.n() == 1 ? " point" : " points")
                + "   selected: " + selected;
    }

    @Override
    public int statusColour() {
        return colour(plot.method());
    }

    /**
     * Samples are one column apart, so a sample far above or below the window only decides that
     * its segment leaves the window within one column: pulling it to a height's distance keeps
     * the drawing the same and spares Java2D coordinates it rasterises slowly.
     */
    private static float onCanvas(double y, int height) {
        return (float) Math.max(-height, Math.min(y, 2.0 * height));
    }

    private void drawConstraints(PGraphics g) {
        g.textFont(fonts.text);
        for (int i = 0; i < plot.n(); i++) {
            if (i == plot.selected()) {
                NumberedDisk.ring(g, plot.t(i), plot.y(i), NumberedDisk.DIAMETER);
            }
            NumberedDisk.draw(g, plot.t(i), plot.y(i), i);
        }
    }

    @Override
    public JSONObject snapshot() {
        JSONArray constraints = new JSONArray();
        for (int i = 0; i < plot.count(); i++) {
            constraints.append(new JSONObject().setDouble("t", plot.t(i)).setDouble("y", plot.y(i)));
        }
        return new JSONObject()
                .setInt("format", lagrange.files.SnapshotReader.FORMAT)
                .setString("mode", plot.name())
                .setJSONArray("constraints", constraints)
                .setInt("n", plot.n())
                .setInt("selected", plot.selected())
                .setString("method", plot.method().label());
    }
}
