package lagrange.view.plot;

import lagrange.plot.ProbeValues;
import lagrange.plot.ShortNumbers;
import lagrange.view.Panel;
import lagrange.view.StillLayer;
import lagrange.view.TextFit;
import lagrange.draw.Face;
import lagrange.draw.Canvas;

/**
 * The pyramid of values at t*, laid out as the lecture draws it: the n constraints' values in
 * the bottom row, each beside its t, each higher entry centred between the two it blends, named
 * in Goldman's notation with its value and its blend weight s; under each constraint its
 * Lagrange weight. The chosen level's entries carry their curves' shades. It stands in the
 * column, beside or below the drawing; past {@code mostRows} rows only those around the chosen
 * level are shown, so that a band below the drawing stays low.
 */
public final class PyramidPanel implements Panel {

    /** Ten cells in a row of 400 units leave each 40: an 11-unit face fits "-0.1667" in 36. */
    public static final Face SMALL = new Face(Face.SANS, false, 11);
    /** Rows in the column beside the drawing, where the panel has the stage's height: all of ten. */
    static final int ROWS_BESIDE = 10;
    /** Rows in the band below the drawing, which takes its height from the drawing. */
    static final int ROWS_BELOW = 3;
    static final float MARGIN = 6;
    static final float LINE = 13;
    private static final int BELOW_TEXT = 0xFF6A6A6A;

    private final ProbeValues values;
    private final int level;
    private final int methodColour;
    private final int mostRows;
    /** Where the still part is kept between frames (the same for every frame's panel), or null. */
    private final StillLayer still;
    /** False while a lesson page's answer is these weights and waits for ENTER. */
    private final boolean weightsShown;
    /** Lines of the title: 2, or 1 (without what s and the weights are) where the panel must be as low as it goes. */
    private final int titleLines;
    /** The width {@link #lines} was measured for. */
    private float linesWidth = Float.NaN;
    private int lines;

    /** The pyramid of {@code values} with {@code level} chosen, at most {@code mostRows} rows of it. */
    PyramidPanel(ProbeValues values, int level, int methodColour, int mostRows) {
        this(values, level, methodColour, mostRows, null);
    }

    /**
     * As above, the part that a drag leaves alone (the chosen level's tinted cells, the entries'
     * names when they have a line of their own, the texts whose numbers stayed) kept in
     * {@code still} from frame to frame: a translucent rounded cell costs Java2D more than its
     * text, and each text the browser's canvas draws costs it more than the numbers it shows.
     */
    PyramidPanel(ProbeValues values, int level, int methodColour, int mostRows, StillLayer still) {
        this(values, level, methodColour, mostRows, still, true, 2);
    }

    private PyramidPanel(ProbeValues values, int level, int methodColour, int mostRows, StillLayer still,
            boolean weightsShown, int titleLines) {
        this.values = values;
        this.level = level;
        this.methodColour = methodColour;
        this.mostRows = mostRows;
        this.still = still;
        this.weightsShown = weightsShown;
        this.titleLines = titleLines;
    }

    /** The same pyramid, its row of weights saying that ENTER shows them: its height stays, so nothing moves on ENTER. */
    @Override
    public Panel withoutWeights() {
        return new PyramidPanel(values, level, methodColour, mostRows, still, false, titleLines);
    }

    /**
     * Fewer rows around the chosen level, as many as fit {@code room}, and at the last the
     * chosen level alone under a one-line title (below the stage of a 600 x 600 window, five
     * points' pyramid keeps one row, ten points' the one-line title too): null where not even
     * that fits.
     */
    @Override
    public Panel within(Canvas g, float width, float room) {
        for (int rows = rows() - 1; rows >= 0; rows--) {
            PyramidPanel fewer = new PyramidPanel(values, level, methodColour, Math.max(rows, 1), still, weightsShown,
                    rows == 0 ? 1 : 2);
            // an entry's lines depend on the values and the width alone: measured once, not again for each form
            fewer.lines = cellLines(g, width);
            fewer.linesWidth = width;
            if (fewer.height(g, width) <= room) {
                return fewer;
            }
        }
        return null;
    }

    private int rows() {
        return Math.min(values.n(), mostRows);
    }

    /** Lines an entry takes: one ("P012 229.6 s 1.532") where all fit so, else two (value over s), else three. */
    private int cellLines(Canvas g, float width) {
        if (width == linesWidth) {
            return lines;
        }
        linesWidth = width;
        lines = countCellLines(g, width);
        return lines;
    }

    /** Measures every entry: the panel's costliest step, so {@link #cellLines} keeps its answer for the width. */
    private int countCellLines(Canvas g, float width) {
        float room = (width - 2 * MARGIN) / values.n() - 6;
        g.textFont(SMALL);
        int most = 1;
        for (int j = 0; j < values.n(); j++) {
            for (int i = 0; i + j < values.n(); i++) {
                String named = PyramidEntries.named(values, j, i);
                String below = PyramidEntries.below(values, j, i);
                if (g.textWidth(named) > room || g.textWidth(below) > room) {
                    return 3;
                }
                if (g.textWidth(named + "  " + below) > room) {
                    most = 2;
                }
            }
        }
        return most;
    }

    /** The title's lines, the rows shown, two lines of weights. */
    @Override
    public float height(Canvas g, float width) {
        return MARGIN + titleLines * LINE + rows() * PyramidEntries.rowHeight(cellLines(g, width)) + 2 * LINE + MARGIN;
    }

    /**
     * The still part (see {@link PyramidEntries}; with the title and the weights while they are
     * the ones before, as while a point is dragged up or down) copied from the layer, the rest
     * drawn over it.
     */
    @Override
    public void draw(Canvas g, float left, float top, float width) {
        PyramidEntries entries = new PyramidEntries(values, level, methodColour, rows(), cellLines(g, width),
                titleLines * LINE);
        boolean labelsKept = values.weightsKept();
        if (!drawStillLayer(g, left, top, width, entries, labelsKept)) {
            drawStill(g, left, top, width, entries, labelsKept);
        }
        if (!labelsKept) {
            labels(g, left, top, width);
        }
        entries.draw(g, left, top, width, PyramidEntries.Part.MOVING);
    }

    private void drawStill(Canvas g, float left, float top, float width, PyramidEntries entries, boolean labelsKept) {
        entries.draw(g, left, top, width, PyramidEntries.Part.STILL);
        if (labelsKept) {
            labels(g, left, top, width);
        }
    }

    /**
     * The still part copied from the layer, drawn again first if any of what it shows changed;
     * false where it cannot be copied (then it is drawn here, each frame).
     */
    private boolean drawStillLayer(Canvas g, float left, float top, float width, PyramidEntries entries,
            boolean labelsKept) {
        if (still == null) {
            return false;
        }
        int lines = cellLines(g, width);
        // all the still part is drawn from: the cells' places, shades and colours, the kept texts
        Object[] key = {left, top, width, values.n(), level, rows(), lines, titleLines, methodColour, weightsShown,
            labelsKept ? labelNumbers() : null, entries.keptTexts()};
        return still.draw(g, left, top, width, height(g, width), key,
                layer -> drawStill(layer, left, top, width, entries, labelsKept));
    }

    /** What the title and the weights are written from, beyond the layout. */
    private Object[] labelNumbers() {
        int n = values.n();
        String[] weights = new String[2 * n];
        for (int i = 0; i < n; i++) {
            weights[2 * i] = values.weightFraction(i);
            weights[2 * i + 1] = values.weightText(i);
        }
        return new Object[] {values.t(), values.weightSum(), weights};
    }

    /** The title's lines, and under the rows the weights (or, on a lesson page, that ENTER shows them). */
    private void labels(Canvas g, float left, float top, float width) {
        int n = values.n();
        g.textFont(SMALL);
        g.fill(0);
        g.textAlign(Canvas.LEFT, Canvas.TOP);
        g.text(TextFit.shorten(g, "Neville's pyramid at t* = " + ShortNumbers.decimal(values.t()) + ", level "
                + level + " of " + (n - 1), width - 2 * MARGIN), left + MARGIN, top + MARGIN);
        if (titleLines == 2) {
            g.text(TextFit.shorten(g, "s = (t* - ti) / (ti+j - ti); under each Pi its weight wi(t*), sum "
                    + ShortNumbers.decimal(values.weightSum()), width - 2 * MARGIN), left + MARGIN, top + MARGIN + LINE);
        }
        float slot = (width - 2 * MARGIN) / n;
        float weightsTop = top + MARGIN + titleLines * LINE + rows() * PyramidEntries.rowHeight(cellLines(g, width));
        g.textAlign(Canvas.CENTER, Canvas.TOP);
        if (!weightsShown) {
            g.fill(BELOW_TEXT);
            g.text(TextFit.shorten(g, "the weights w0 ... w" + (n - 1) + ": the page's answer, ENTER shows them",
                    width - 2 * MARGIN), left + width / 2, weightsTop + LINE / 2);
            return;
        }
        g.fill(0);
        for (int i = 0; i < n; i++) {
            float x = left + MARGIN + slot * (i + 0.5f);
            // the fraction beside the name, the decimal below: each line fits its slot
            g.text(TextFit.shorten(g, ("w" + i + " " + values.weightFraction(i)).trim(), slot), x, weightsTop);
            g.text(TextFit.shorten(g, values.weightText(i), slot), x, weightsTop + LINE);
        }
    }
}
