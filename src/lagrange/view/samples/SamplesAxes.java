package lagrange.view.samples;

import lagrange.mode.Decimals;
import lagrange.Neville.Method;
import lagrange.samples.SampledFunction;
import lagrange.samples.SamplesFrame;
import lagrange.draw.Canvas;

/**
 * The function-samples mode's axes, in f's units: x from -1 to 1 under the function's panel,
 * f's values up its left side, the error's decades up the error panel's; and the legend that
 * names the curves.
 */
final class SamplesAxes {

    /** Ticks a panel's side gets: its range in quarters. */
    private static final int QUARTERS = 4;
    /** The error axis is labelled every this many decades. */
    private static final int DECADES_PER_LABEL = 4;
    private static final int TICK = 4;

    private SamplesAxes() {
    }

    /** Both panels' frames, grid lines and labels; the font must be set. */
    static void draw(Canvas g, SamplesFrame frame, SampledFunction f) {
        g.textAlign(Canvas.RIGHT, Canvas.CENTER);
        for (int q = 0; q <= QUARTERS; q++) {
            double value = f.low() + q * (f.high() - f.low()) / QUARTERS;
            float y = (float) frame.pixelY(f, value);
            grid(g, frame, y, value == 0);
            g.fill(AXIS_TEXT);
            g.text(number(value), frame.left() - TICK - 2, y);
        }
        for (int q = 0; q <= QUARTERS; q++) {
            double x = SampledFunction.A + q * (SampledFunction.B - SampledFunction.A) / QUARTERS;
            float px = (float) frame.pixelX(x);
            // the end labels lean inwards: the first clear of the y axis's labels, the last of the stage's edge
            g.textAlign(q == 0 ? Canvas.LEFT : q == QUARTERS ? Canvas.RIGHT : Canvas.CENTER, Canvas.TOP);
            g.stroke(FunctionSamplesView.AXIS_COLOUR);
            g.strokeWeight(1);
            g.line(px, frame.bottom(), px, frame.bottom() + TICK);
            g.fill(AXIS_TEXT);
            g.text(number(x), px, frame.bottom() + TICK);
        }
        g.textAlign(Canvas.RIGHT, Canvas.CENTER);
        int lowest = (int) Math.round(Math.log10(SamplesFrame.SMALLEST_ERROR));
        int highest = (int) Math.round(Math.log10(SamplesFrame.LARGEST_ERROR));
        for (int decade = lowest; decade <= highest; decade += DECADES_PER_LABEL) {
            float y = (float) frame.errorY(Math.pow(10, decade));
            g.stroke(FunctionSamplesView.GRID_COLOUR);
            g.strokeWeight(1);
            g.line(frame.left(), y, frame.right(), y);
            g.fill(AXIS_TEXT);
            g.text(decade == 0 ? "1" : "1e" + decade, frame.left() - TICK - 2, y);
        }
        g.noFill();
        g.stroke(FunctionSamplesView.AXIS_COLOUR);
        g.strokeWeight(1);
        g.rect(frame.left(), frame.top(), frame.right() - frame.left(), frame.bottom() - frame.top());
        g.rect(frame.left(), frame.errorTop(), frame.right() - frame.left(), frame.errorBottom() - frame.errorTop());
    }

    private static final int AXIS_TEXT = 0xFF404040;
    /** f's name, a darker grey than its curve, to be read. */
    private static final int LEGEND_GREY = 0xFF8C8C8C;
    /** How far a legend line's white ground reaches beyond its text. */
    private static final float GROUND = 2;

    private static void grid(Canvas g, SamplesFrame frame, float y, boolean zero) {
        g.stroke(zero ? FunctionSamplesView.AXIS_COLOUR : FunctionSamplesView.GRID_COLOUR);
        g.strokeWeight(1);
        g.line(frame.left(), y, frame.right(), y);
    }

    /** -1, -0.5, 0, 0.5, 1: no trailing zeros, never "-0". */
    static String number(double value) {
        if (value == 0) {
            return "0";
        }
        String text = Decimals.fixed(value, 2);
        return text.replaceAll("0+$", "").replaceAll("\\.$", "");
    }

    /**
     * What is drawn: f in grey, P in the method's colour, the error panel's |P - f|. At the top,
     * an eighth in from the left: where none of the functions goes, and where the polynomial's
     * swings near the ends do not reach. Each line lies on its own white ground, so that a curve
     * that does pass there (the error at n = 40 reaches the panel's top) runs behind it, never
     * through it (issue 27, item 16).
     */
    static void legend(Canvas g, SamplesFrame frame, SampledFunction f, int n, Method method, int colour) {
        g.textAlign(Canvas.LEFT, Canvas.TOP);
        float x = frame.left() + (frame.right() - frame.left()) / 8f;
        grounded(g, "f(x) = " + f.formula(), x, frame.top() + 3, LEGEND_GREY);
        grounded(g, "P, degree " + (n - 1) + ", " + method.label(), x, frame.top() + 19, colour);
        grounded(g, "|P(x) - f(x)|, log scale", frame.left() + 6, frame.errorTop() + 3, AXIS_TEXT);
    }

    /** A line of text from its top left corner, on a white ground a little larger than it. */
    private static void grounded(Canvas g, String text, float x, float top, int colour) {
        g.noStroke();
        g.fill(255);
        g.rect(x - GROUND, top - GROUND, g.textWidth(text) + 2 * GROUND, g.textAscent() + g.textDescent() + 2 * GROUND);
        g.fill(colour);
        g.text(text, x, top);
    }
}
