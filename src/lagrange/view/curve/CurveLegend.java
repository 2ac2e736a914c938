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
 * drawing, so that it never hides a curve; below it, two entries a row.
 */
final class CurveLegend implements Panel {

    static final int LINE = 17;
    static final int SAMPLE_LENGTH = 22;
    private static final int PADDING = 6;
    private static final int GAP = 6;
    /** The room of one entry: the longest label, "J-spline s = 1.5: quintic B-spline", and its stroke fit in it. */
    static final float ENTRY = 280;

    private final CurveSettings settings;
    private final ToIntFunction<Scheme> colours;
    private final Face font;
    /** Whether the legend keeps the room of every curve it can name, shown or not: see {@link #height}. */
    private final boolean keepsRoom;

    /**
     * The legend of the curves {@code settings} shows, each in its colour, written in {@code
     * font}; when {@code keepsRoom}, as high as with every curve on.
     */
    CurveLegend(CurveSettings settings, ToIntFunction<Scheme> colours, Face font, boolean keepsRoom) {
        this.settings = settings;
        this.colours = colours;
        this.font = font;
        this.keepsRoom = keepsRoom;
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

    /** Entries side by side where the width has room for two, as in the band below the stage. */
    static int columns(float width) {
        return width >= 2 * ENTRY ? 2 : 1;
    }

    /**
     * The height of the curves shown, or, keeping room, of all of them: in the band below the
     * stage a curve turned on or off (j, g, c) then never moves the stage under the pointer
     * (issue 27, item 3).
     */
    @Override
    public float height(Canvas g, float width) {
        int entries = keepsRoom ? Scheme.values().length : labels(settings).size();
        int columns = columns(width);
        return LINE * ((entries + columns - 1) / columns) + PADDING;
    }

    @Override
    public void draw(Canvas g, float left, float top, float width) {
        List<String> labels = labels(settings);
        g.textFont(font);
        g.textAlign(Canvas.LEFT, Canvas.CENTER);
        int columns = columns(width);
        float entry = width / columns;
        int shown = 0;
        for (Scheme scheme : Scheme.values()) {
            if (!settings.shows(scheme)) {
                continue;
            }
            float x = left + entry * (shown % columns) + PADDING;
            float y = top + PADDING / 2f + LINE * (shown / columns + 0.5f);
            float textLeft = x + SAMPLE_LENGTH + GAP;
            int colour = colours.applyAsInt(scheme);
            g.stroke(colour);
            g.strokeWeight(CurveStroke.WEIGHT);
            g.line(x, y, x + SAMPLE_LENGTH, y);
            g.fill(colour);
            g.text(TextFit.shorten(g, labels.get(shown), x - PADDING + entry - PADDING - textLeft), textLeft, y - 1);
            shown++;
        }
    }
}
