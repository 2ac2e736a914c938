package lagrange.view.plot;

import lagrange.draw.Canvas;
import lagrange.plot.ProbeValues;
import lagrange.plot.Pyramid;
import lagrange.window.Layout;

/**
 * The pyramid's drawing in the plot itself: the chosen level's intermediate polynomials, thin,
 * each in its own shade; the level below that they blend, fainter; the probe at t*, with a dot
 * where it meets each curve, and the apex marked on the polynomial.
 */
public final class PyramidCurves {

    /**
     * One shade per run of the chosen level (at most 9, for 10 points at level 1), none red,
     * green or grey, so that no run looks like the polynomial or the level below; neighbouring
     * runs alternate warm and cool.
     */
    private static final int[] SHADES = {
        0xFFFF7F0E, 0xFF1F77B4, 0xFF9467BD, 0xFF17A2B8, 0xFF8C564B,
        0xFFE377C2, 0xFF9A9A00, 0xFF3949AB, 0xFFD4A017,
    };
    static final int BELOW_COLOUR = 0xFFB4B4B4;
    public static final int PROBE_COLOUR = 0xFF404040;
    /** Two pixels: thin beside the polynomial's 2.5, yet every column has a pixel wholly in the shade. */
    private static final float RUN_WEIGHT = 2;
    private static final float BELOW_WEIGHT = 1;
    private static final float DOT = 7;
    private static final float BELOW_DOT = 5;
    public static final float APEX_DOT = 11;
    /** The probe's label's white ground: a line of the body text. */
    private static final float LABEL_HEIGHT = 16;

    private PyramidCurves() {
    }

    /** The shade of run i of the chosen level, in the plot and in the panel. */
    static int shade(int i) {
        return SHADES[i % SHADES.length];
    }

    /** Which runs i..i+j of the pyramid to draw. */
    interface Runs {

        Runs ALL = (j, i) -> true;

        boolean has(int j, int i);

        /** The runs through constraint k: those a drag of it changes. */
        static Runs through(int k) {
            return (j, i) -> i <= k && k <= i + j;
        }

        /** The runs not through constraint k: those a drag of it leaves as they are. */
        static Runs besides(int k) {
            return (j, i) -> !through(k).has(j, i);
        }
    }

    /** The runs' curves of the chosen level and the one below; drawn under the polynomial. */
    static void drawCurves(Canvas g, Pyramid pyramid, int n) {
        drawCurves(g, pyramid, n, Runs.ALL);
    }

    /** Those of the curves above that are in {@code runs}, the level below first. */
    static void drawCurves(Canvas g, Pyramid pyramid, int n, Runs runs) {
        int level = pyramid.level();
        g.noFill();
        // thin lines need no mitre: a bevel costs Java2D less at the sharp turns of steep runs
        g.strokeJoin(Canvas.BEVEL);
        // level 0's polynomials are the constants y_i: the disks themselves show them
        if (level >= 2) {
            g.stroke(BELOW_COLOUR);
            g.strokeWeight(BELOW_WEIGHT);
            // the faint one-pixel context lines are drawn aliased: antialiasing was two thirds of
            // the pyramid's stroking time, and on a pale grey hairline its steps hardly show
            g.antialiasing(false);
            for (int i = 0; i + level - 1 < n; i++) {
                if (runs.has(level - 1, i)) {
                    PlotPolyline.draw(g, pyramid.curve(level - 1, i));
                }
            }
            g.antialiasing(true);
        }
        g.strokeWeight(RUN_WEIGHT);
        for (int i = 0; i + level < n; i++) {
            if (runs.has(level, i)) {
                g.stroke(shade(i));
                PlotPolyline.draw(g, pyramid.curve(level, i));
            }
        }
        g.strokeJoin(Canvas.MITER);
    }

    /** The probe's line from {@code top} to {@code bottom}, with t* written at the end the panel leaves free. */
    static void drawProbe(Canvas g, Pyramid pyramid, float top, float bottom, boolean labelBelow) {
        float x = (float) pyramid.probe();
        g.stroke(PROBE_COLOUR);
        g.strokeWeight(1.5f);
        g.line(x, top, x, bottom);
        String label = "t* = " + lagrange.plot.ShortNumbers.decimal(pyramid.probe()) + (pyramid.probeHeld() ? ", held" : "");
        float width = g.textWidth(label) + 6;
        float left = Math.max(0, Math.min(x - width / 2, Layout.STAGE - width));
        float y = labelBelow ? bottom - LABEL_HEIGHT : top;
        float step = labelBelow ? -LABEL_HEIGHT : LABEL_HEIGHT;
        // the dots at t* are drawn after the label: it moves along the probe until none covers it
        while (coversLabel(pyramid, y) && y + step >= top && y + step <= bottom - LABEL_HEIGHT) {
            y += step;
        }
        g.noStroke();
        g.fill(255);
        g.rect(left, y, width, LABEL_HEIGHT);
        g.fill(PROBE_COLOUR);
        g.textAlign(Canvas.CENTER, Canvas.CENTER);
        g.text(label, left + width / 2, y + 7);
    }

    /**
     * Whether a dot at t* (any level's value above the constraints': the pyramid's, and the key
     * idea's G, B and R, which are its values for n = 3) would lie on a label from {@code y}.
     */
    static boolean coversLabel(Pyramid pyramid, float y) {
        if (!pyramid.hasPolynomial()) {
            return false;
        }
        ProbeValues values = pyramid.atProbe();
        for (int j = 1; j < values.n(); j++) {
            for (int i = 0; i + j < values.n(); i++) {
                float dot = PlotPolyline.onCanvas(values.value(j, i), Layout.STAGE);
                if (dot + APEX_DOT / 2 > y && dot - APEX_DOT / 2 < y + LABEL_HEIGHT) {
                    return true;
                }
            }
        }
        return false;
    }

    /** A dot at t* on each drawn run's curve, and the apex on the polynomial (in the method's colour). */
    static void drawDots(Canvas g, ProbeValues values, int level, int methodColour) {
        float x = (float) values.t();
        int n = values.n();
        g.strokeWeight(1);
        g.stroke(255);
        if (level >= 2) {
            g.fill(BELOW_COLOUR);
            for (int i = 0; i + level - 1 < n; i++) {
                dot(g, x, values.value(level - 1, i), BELOW_DOT);
            }
        }
        for (int i = 0; i + level < n; i++) {
            g.fill(shade(i));
            dot(g, x, values.value(level, i), DOT);
        }
        g.stroke(0);
        g.strokeWeight(1.5f);
        g.fill(methodColour);
        dot(g, x, values.value(n - 1, 0), APEX_DOT);
    }

    private static void dot(Canvas g, float x, double y, float diameter) {
        g.ellipse(x, PlotPolyline.onCanvas(y, Layout.STAGE), diameter, diameter);
    }
}
