package lagrange.view.curve;

import java.util.ArrayList;
import java.util.List;
import java.util.function.ToIntFunction;
import lagrange.curve.CurveSettings;
import lagrange.curve.Scheme;
import lagrange.view.CurveStroke;
import lagrange.view.Panel;
import lagrange.view.TextFit;
import lagrange.draw.Face;
import lagrange.draw.Canvas;

/**
 * Names each curve shown, in its colour, beside a stroke of it: with two or three curves on the
 * same points a student must know which is which. It stands in the column, beside or below the
 * drawing, so that it never hides a curve.
 */
final class CurveLegend implements Panel {

    static final int LINE = 17;
    static final int SAMPLE_LENGTH = 22;
    private static final int PADDING = 6;
    private static final int GAP = 6;

    private final CurveSettings settings;
    private final ToIntFunction<Scheme> colours;
    private final Face font;

    /** The legend of the curves {@code settings} shows, each in its colour, written in {@code font}. */
    CurveLegend(CurveSettings settings, ToIntFunction<Scheme> colours, Face font) {
        this.settings = settings;
        this.colours = colours;
        this.font = font;
    }

    /** The legend's lines, one per curve shown, in the order they are listed. */
    static List<String> labels(CurveSettings settings) {
        List<String> labels = new ArrayList<>();
        for (Scheme scheme : Scheme.values()) {
            if (settings.shows(scheme)) {
                labels.add(label(scheme, settings));
            }
        }
        return labels;
    }

    static String label(Scheme scheme, CurveSettings settings) {
        return switch (scheme) {
            case LECTURE -> "Neville subdivision, " + CurveSettings.name(settings.parametrization()) + " t";
            case J_SPLINE -> {
                String name = CurveSettings.name(settings.s());
                yield "J-spline s = " + CurveSettings.format(settings.s()) + (name.isEmpty() ? "" : ": " + name);
            }
            case GLOBAL -> "global polynomial, chordal t";
            case CATMULL_ROM -> "Catmull-Rom, centripetal t";
        };
    }

    @Override
    public float height(Canvas g, float width) {
        return LINE * labels(settings).size() + PADDING;
    }

    @Override
    public void draw(Canvas g, float left, float top, float width) {
        List<String> labels = labels(settings);
        g.textFont(font);
        g.textAlign(Canvas.LEFT, Canvas.CENTER);
        float textLeft = left + PADDING + SAMPLE_LENGTH + GAP;
        int line = 0;
        for (Scheme scheme : Scheme.values()) {
            if (!settings.shows(scheme)) {
                continue;
            }
            float y = top + PADDING / 2f + LINE * (line + 0.5f);
            int colour = colours.applyAsInt(scheme);
            g.stroke(colour);
            g.strokeWeight(CurveStroke.WEIGHT);
            g.line(left + PADDING, y, left + PADDING + SAMPLE_LENGTH, y);
            g.fill(colour);
            g.text(TextFit.shorten(g, labels.get(line), left + width - PADDING - textLeft), textLeft, y - 1);
            line++;
        }
    }
}
