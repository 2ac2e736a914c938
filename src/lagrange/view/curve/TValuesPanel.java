package lagrange.view.curve;

import java.util.List;
import lagrange.Subdivision.Parametrization;
import lagrange.curve.CurveSettings;
import lagrange.draw.Canvas;
import lagrange.draw.Face;
import lagrange.plot.ShortNumbers;
import lagrange.view.Panel;
import lagrange.view.TextFit;

/**
 * The lecture curve's t-values, which its Neville steps are taken at ("use edge-lengths to
 * compute the t-values"): how an edge adds to t, then t_i of every clicked point, a few to a
 * row. A new point of an edge lies at the middle of its two t-values. It stands in the column
 * beside the drawing, under the legend.
 */
final class TValuesPanel implements Panel {

    static final float LINE = 17;
    private static final float PADDING = 6;
    /** Room for "t29 = 12345.6" and the gap after it. */
    static final float ENTRY = 120;
    static final int TEXT = 0xFF303030;

    private final double[] t;
    private final Parametrization parametrization;
    private final Face font;

    /** The t-values {@code t} of the clicked points, made with {@code parametrization}'s steps. */
    TValuesPanel(double[] t, Parametrization parametrization, Face font) {
        this.t = t.clone();
        this.parametrization = parametrization;
        this.font = font;
    }

    /** How one edge adds to t, as its first line says it. */
    static String title(Parametrization parametrization) {
        String step = switch (parametrization) {
            case UNIFORM -> "1";
            case CHORDAL -> "its length";
            case CENTRIPETAL -> "\u221Aits length";
        };
        return "t-values, " + CurveSettings.name(parametrization) + " (u): each edge adds " + step;
    }

    /** Entries to a row in a panel {@code width} wide: at least one. */
    static int columns(float width) {
        return Math.max(1, (int) ((width - 2 * PADDING) / ENTRY));
    }

    /** "t3 = 412.5": the entry of point i. */
    String entry(int i) {
        return "t" + i + " = " + ShortNumbers.decimal(t[i]);
    }

    /** The title's lines: wrapped between words where the column is narrow, never cut. */
    private List<String> titleLines(Canvas g, float width) {
        g.textFont(font);
        return TextFit.wrap(g, title(parametrization), 2, width - 2 * PADDING);
    }

    @Override
    public float height(Canvas g, float width) {
        int columns = columns(width);
        return LINE * (titleLines(g, width).size() + (t.length + columns - 1) / columns) + PADDING;
    }

    @Override
    public void draw(Canvas g, float left, float top, float width) {
        List<String> title = titleLines(g, width);
        g.textAlign(Canvas.LEFT, Canvas.CENTER);
        g.fill(SubdivisionCurveView.CURVE_COLOUR);
        float x = left + PADDING;
        float y = top + PADDING / 2f + LINE / 2;
        for (int line = 0; line < title.size(); line++) {
            g.text(title.get(line), x, y + LINE * line - 1);
        }
        g.fill(TEXT);
        int columns = columns(width);
        float first = y + LINE * title.size();
        for (int i = 0; i < t.length; i++) {
            g.text(TextFit.shorten(g, entry(i), ENTRY - PADDING), x + ENTRY * (i % columns), first + LINE * (i / columns) - 1);
        }
    }
}
