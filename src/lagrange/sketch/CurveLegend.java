package lagrange.sketch;

import java.util.ArrayList;
import java.util.List;
import lagrange.curve.CurveSettings;
import lagrange.curve.Scheme;
import processing.core.PConstants;
import processing.core.PGraphics;

/**
 * A small box at the top right of the drawing area that names each curve shown, in its colour,
 * beside a stroke of it: with two or three curves on the same points a student must know which
 * is which.
 */
final class CurveLegend {

    static final int RIGHT_MARGIN = 10;
    /** Just below the header's band (drawn over whatever lies under it), where the legend starts. */
    static final int TOP = Header.TOP_BAND + 6;
    static final int LINE = 17;
    static final int SAMPLE_LENGTH = 22;
    private static final int PADDING = 6;
    private static final int GAP = 6;

    private CurveLegend() {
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

    /** Draws the legend; {@code colours} gives each scheme's colour. The font must be set. */
    static void draw(PGraphics g, CurveSettings settings, java.util.function.ToIntFunction<Scheme> colours) {
        List<String> labels = labels(settings);
        float widest = 0;
        for (String label : labels) {
            widest = Math.max(widest, g.textWidth(label));
        }
        float width = PADDING + SAMPLE_LENGTH + GAP + widest + PADDING;
        float left = g.width - RIGHT_MARGIN - width;
        g.noStroke();
        g.fill(255, 220);
        g.rect(left, TOP, width, LINE * labels.size() + PADDING);
        g.textAlign(PConstants.LEFT, PConstants.CENTER);
        int line = 0;
        for (Scheme scheme : Scheme.values()) {
            if (!settings.shows(scheme)) {
                continue;
            }
            float y = TOP + PADDING / 2f + LINE * (line + 0.5f);
            int colour = colours.applyAsInt(scheme);
            g.stroke(colour);
            g.strokeWeight(CurveStroke.WEIGHT);
            g.line(left + PADDING, y, left + PADDING + SAMPLE_LENGTH, y);
            g.fill(colour);
            g.text(labels.get(line), left + PADDING + SAMPLE_LENGTH + GAP, y - 1);
            line++;
        }
    }
}
