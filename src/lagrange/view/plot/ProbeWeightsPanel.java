package lagrange.view.plot;

import lagrange.plot.FunctionPlot;
import lagrange.plot.ProbeValues;
import lagrange.plot.Pyramid;
import lagrange.plot.ShortNumbers;
import lagrange.draw.Canvas;
import lagrange.view.Fonts;
import lagrange.view.NumberedDisk;
import lagrange.view.Panel;
import lagrange.view.TableRow;
import lagrange.view.TextFit;

/**
 * The plot explained without the pyramid ('v'), for the column beside it: the polynomial in
 * Lagrange's form at the probe t*, one row a point (its t_i, its value P_i, its weight w_i(t*),
 * as a fraction too when it is a small one), P(t*) as the weighted sum and the weights' sum, 1.
 * The same numbers as the pyramid's bottom row and apex ({@link ProbeValues}), so that 'v' then
 * shows how Neville's blends reach them. Where two points share a t there is no polynomial: the
 * rows give the points alone and say why.
 */
final class ProbeWeightsPanel implements Panel {

    static final float MARGIN = 6;
    static final float TITLE_LINE = 20;
    static final float LINE = 17;
    static final int NOTE_COLOUR = 0xFF6A6A6A;
    /** Where the columns start, as shares of the width: the point, t_i, P_i, w_i(t*), its fraction. */
    private static final float[] COLUMNS = {0, 0.13f, 0.31f, 0.52f, 0.78f};
    /** Above the rows: the title, what t* follows, the columns' heads; below: P(t*) and the sum. */
    private static final int LINES_ABOVE = 2;
    private static final int LINES_BELOW = 2;

    private final FunctionPlot plot;
    private final Fonts fonts;
    private final int methodColour;
    /** False while a lesson page's answer is these weights and waits for ENTER. */
    private final boolean weightsShown;

    ProbeWeightsPanel(FunctionPlot plot, Fonts fonts, int methodColour) {
        this(plot, fonts, methodColour, true);
    }

    private ProbeWeightsPanel(FunctionPlot plot, Fonts fonts, int methodColour, boolean weightsShown) {
        this.plot = plot;
        this.fonts = fonts;
        this.methodColour = methodColour;
        this.weightsShown = weightsShown;
    }

    /** The same rows, the weights left blank and the last line saying that ENTER shows them: the height stays. */
    @Override
    public Panel withoutWeights() {
        return new ProbeWeightsPanel(plot, fonts, methodColour, false);
    }

    @Override
    public float height(Canvas g, float width) {
        return MARGIN + TITLE_LINE + LINE * (LINES_ABOVE + plot.n() + LINES_BELOW) + MARGIN;
    }

    @Override
    public void draw(Canvas g, float left, float top, float width) {
        Pyramid pyramid = plot.pyramid();
        ProbeValues values = pyramid.hasPolynomial() ? pyramid.atProbe() : null;
        float x = left + MARGIN;
        float room = width - 2 * MARGIN;
        g.textAlign(Canvas.LEFT, Canvas.TOP);
        g.textFont(fonts.heading);
        g.fill(0);
        String title = values == null ? "The points: no polynomial through them"
                : "Lagrange's form at t* = " + ShortNumbers.decimal(values.t());
        g.text(TextFit.shorten(g, title, room), x, top + MARGIN);
        float y = top + MARGIN + TITLE_LINE;
        g.textFont(fonts.text);
        g.fill(NOTE_COLOUR);
        String probe = pyramid.probeHeld() ? "t* held where it is" : "t* follows the pointer's x";
        g.text(TextFit.shorten(g, probe + "; v: Neville's pyramid", room), x, y);
        y += LINE;
        TableRow.draw(g, new String[] {"", "ti", "Pi", "wi(t*)", ""}, COLUMNS, x, y, room);
        for (int i = 0; i < plot.n(); i++) {
            y += LINE;
            g.fill(i == plot.selected() ? NumberedDisk.SELECTED_COLOUR : 0xFF000000);
            TableRow.draw(g, row(values, i), COLUMNS, x, y, room);
        }
        y += LINE;
        g.fill(methodColour);
        g.text(TextFit.shorten(g, values == null ? "two of the points share a t" : "P(t*) = \u03a3 wi(t*) Pi = "
                + values.valueText(values.n() - 1, 0), room), x, y);
        y += LINE;
        g.fill(values == null || weightsShown ? 0xFF000000 : NOTE_COLOUR);
        g.text(TextFit.shorten(g, lastLine(values), room), x, y);
    }

    /** Point i's row: its name, t, value and weight, or the point alone where there is no polynomial. */
    private String[] row(ProbeValues values, int i) {
        if (values == null) {
            return new String[] {"P" + i, ShortNumbers.decimal(plot.t(i)), ShortNumbers.decimal(plot.y(i)), "", ""};
        }
        return new String[] {"P" + i, values.nodeText(i), values.valueText(0, i),
            weightsShown ? values.weightText(i) : "", weightsShown ? values.weightFraction(i) : ""};
    }

    private String lastLine(ProbeValues values) {
        if (values == null) {
            return "move one of them off the other's t";
        }
        if (!weightsShown) {
            return "the weights: the page's answer, ENTER shows them";
        }
        return "\u03a3 wi(t*) = " + ShortNumbers.decimal(values.weightSum()) + ": a constant is reproduced";
    }
}
