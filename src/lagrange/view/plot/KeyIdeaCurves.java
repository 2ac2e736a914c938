package lagrange.view.plot;

import lagrange.draw.Canvas;
import lagrange.plot.KeyIdea;

/**
 * The key idea's curves in the plot, in the slide's colours: G(t) through P0 and P1 in green,
 * B(t) through P1 and P2 in blue, their blend R(t) in red over the polynomial (which it is), and
 * at the probe a dot on each with f(t*) written beside R's.
 */
final class KeyIdeaCurves {

    static final int G_COLOUR = 0xFF00A000;
    static final int B_COLOUR = 0xFF1060E0;
    static final int R_COLOUR = 0xFFE00000;
    private static final float LINE_WEIGHT = 2;
    /** Wider than the polynomial's 2.5, so that R covers it whichever method drew it. */
    private static final float R_WEIGHT = 3.5f;
    private static final float DOT = 8;
    private static final float LABEL_HEIGHT = 16;
    private static final float LABEL_GAP = 8;

    private KeyIdeaCurves() {
    }

    /** G, B and R at every column. */
    static void drawCurves(Canvas g, KeyIdea idea) {
        g.noFill();
        g.strokeWeight(LINE_WEIGHT);
        g.stroke(G_COLOUR);
        PlotPolyline.draw(g, idea.curveG());
        g.stroke(B_COLOUR);
        PlotPolyline.draw(g, idea.curveB());
        g.strokeWeight(R_WEIGHT);
        g.stroke(R_COLOUR);
        PlotPolyline.draw(g, idea.curveR());
    }

    /**
     * The dots at t* on G, B and R, and f(t*) written beside R's, on the side of the probe
     * with room for it, kept between {@code top} and {@code bottom}. The font must be set.
     */
    static void drawAtProbe(Canvas g, KeyIdea idea, double t, float top, float bottom) {
        float x = (float) t;
        g.stroke(255);
        g.strokeWeight(1);
        int[] colours = {G_COLOUR, B_COLOUR, R_COLOUR};
        double[] ys = {idea.g(t), idea.b(t), idea.r(t)};
        for (int k = 0; k < colours.length; k++) {
            g.fill(colours[k]);
            g.ellipse(x, PlotPolyline.onCanvas(ys[k], g.height()), DOT, DOT);
        }
        String label = idea.fAt(t);
        float[] box = labelBox(g, idea, t, top, bottom);
        float left = box[0];
        float y = box[1];
        float width = box[2];
        g.noStroke();
        g.fill(255, 230);
        g.rect(left, y, width, LABEL_HEIGHT);
        g.fill(R_COLOUR);
        g.textAlign(Canvas.LEFT, Canvas.CENTER);
        g.text(label, left + 3, y + LABEL_HEIGHT / 2 - 1);
    }

    /**
     * Where f(t*) is written: {left, top, width, height}, beside R's dot on the side of the probe
     * with room for it (the right one first), kept on the stage and between top and bottom. The
     * font must be set.
     */
    static float[] labelBox(Canvas g, KeyIdea idea, double t, float top, float bottom) {
        float x = (float) t;
        float width = g.textWidth(idea.fAt(t)) + 6;
        float left = x + LABEL_GAP + width <= g.width() ? x + LABEL_GAP : Math.max(0, x - LABEL_GAP - width);
        float y = (float) Math.max(top, Math.min(idea.r(t) - LABEL_HEIGHT / 2, bottom - LABEL_HEIGHT));
        return new float[] {left, y, width, LABEL_HEIGHT};
    }
}
