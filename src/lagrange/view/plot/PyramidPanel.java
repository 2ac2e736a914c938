package lagrange.view.plot;

import lagrange.plot.ProbeValues;
import lagrange.plot.Pyramid;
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
    private static final float ROW_GAP = 3;
    private static final int BELOW_TEXT = 0xFF6A6A6A;
    private static final int CELL_TINT_ALPHA = 0x38;

    private final ProbeValues values;
    private final int level;
    private final int methodColour;
    private final int mostRows;
    /** Where the still part is kept between frames (the same for every frame's panel), or null. */
    private final StillLayer still;
    /** False while a lesson page's answer is these weights and waits for ENTER. */
    private final boolean weightsShown;
    /** The width {@link #lines} was measured for. */
    private float linesWidth = Float.NaN;
    private int lines;

    /** What a frame draws of the entries: the still part a layer may keep, or the part that changes with the values. */
    private enum Part { STILL, VALUES }

    /** The pyramid of {@code values} with {@code level} chosen, at most {@code mostRows} rows of it. */
    PyramidPanel(ProbeValues values, int level, int methodColour, int mostRows) {
        this(values, level, methodColour, mostRows, null);
    }

    /**
     * As above, the part that does not change with the values (the chosen level's tinted cells,
     * and the entries' names when they have a line of their own) kept in {@code still} from
     * frame to frame: a translucent rounded cell costs Java2D more than its text.
     */
    PyramidPanel(ProbeValues values, int level, int methodColour, int mostRows, StillLayer still) {
        this(values, level, methodColour, mostRows, still, true);
    }

    private PyramidPanel(ProbeValues values, int level, int methodColour, int mostRows, StillLayer still,
            boolean weightsShown) {
        this.values = values;
        this.level = level;
        this.methodColour = methodColour;
        this.mostRows = mostRows;
        this.still = still;
        this.weightsShown = weightsShown;
    }

    /** The same pyramid, its row of weights saying that ENTER shows them: its height stays, so nothing moves on ENTER. */
    @Override
    public Panel withoutWeights() {
        return new PyramidPanel(values, level, methodColour, mostRows, still, false);
    }

    /** The lowest row shown: rows lowest..lowest+rows-1 hold the chosen level and the one below. */
    static int lowestRow(int n, int level, int rows) {
        return Math.max(0, Math.min(level - rows / 2, n - rows));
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
                if (g.textWidth(named(j, i)) > room || g.textWidth(below(j, i)) > room) {
                    return 3;
                }
                if (g.textWidth(named(j, i) + "  " + below(j, i)) > room) {
                    most = 2;
                }
            }
        }
        return most;
    }

    /** An entry's name and its value at t*. */
    private String named(int j, int i) {
        return Pyramid.name(j, i) + " " + values.valueText(j, i);
    }

    /** Under an entry: its blend weight s; in the bottom row, the constraint's t, so that every P_i is read with its t_i. */
    private String below(int j, int i) {
        return j > 0 ? "s " + values.blendText(j, i) : "t " + values.nodeText(i);
    }

    private static float rowHeight(int lines) {
        return lines * LINE + ROW_GAP;
    }

    /** A title of two lines, the rows shown, two lines of weights. */
    @Override
    public float height(Canvas g, float width) {
        return MARGIN + 2 * LINE + rows() * rowHeight(cellLines(g, width)) + 2 * LINE + MARGIN;
    }

    @Override
    public void draw(Canvas g, float left, float top, float width) {
        int lines = cellLines(g, width);
        if (!drawStillLayer(g, left, top, width, lines)) {
            entries(g, left, top, width, lines, Part.STILL);
        }
        int n = values.n();
        g.textFont(SMALL);
        g.fill(0);
        g.textAlign(Canvas.LEFT, Canvas.TOP);
        g.text(TextFit.shorten(g, "Neville's pyramid at t* = " + ShortNumbers.decimal(values.t()) + ", level "
                + level + " of " + (n - 1), width - 2 * MARGIN), left + MARGIN, top + MARGIN);
        g.text(TextFit.shorten(g, "s = (t* - ti) / (ti+j - ti); under each Pi its weight wi(t*), sum "
                + ShortNumbers.decimal(values.weightSum()), width - 2 * MARGIN), left + MARGIN, top + MARGIN + LINE);

        entries(g, left, top, width, lines, Part.VALUES);
        float slot = (width - 2 * MARGIN) / n;
        float weightsTop = top + MARGIN + 2 * LINE + rows() * rowHeight(lines);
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

    /**
     * The still part copied from the layer, drawn again first if any of what it shows changed;
     * false where it cannot be copied (then it is drawn here, each frame).
     */
    private boolean drawStillLayer(Canvas g, float left, float top, float width, int lines) {
        if (still == null) {
            return false;
        }
        // all the still part is drawn from: the names and the cells' places, shades and colours
        Object[] key = {left, top, width, values.n(), level, rows(), lines, methodColour};
        return still.draw(g, left, top, width, height(g, width), key,
                layer -> entries(layer, left, top, width, lines, Part.STILL));
    }

    /** The shown rows' entries, or their part {@code part}, the panel's corner at (left, top). */
    private void entries(Canvas g, float left, float top, float width, int lines, Part part) {
        int n = values.n();
        float slot = (width - 2 * MARGIN) / n;
        int rows = rows();
        g.textFont(SMALL);
        int lowest = lowestRow(n, level, rows);
        int highest = lowest + rows - 1;
        float rowsTop = top + MARGIN + 2 * LINE;
        g.textAlign(Canvas.CENTER, Canvas.TOP);
        for (int j = highest; j >= lowest; j--) {
            float y = rowsTop + (highest - j) * rowHeight(lines);
            for (int i = 0; i + j < n; i++) {
                float x = left + MARGIN + slot * (i + j / 2f + 0.5f);
                if (part == Part.STILL) {
                    still(g, j, i, x, y, slot, lines, textColour(j, n), j == level);
                } else {
                    cell(g, j, i, x, y, slot, lines, textColour(j, n));
                }
            }
        }
    }

    /** The apex in the polynomial's colour, the level below greyed as its curves are, the rest black. */
    private int textColour(int j, int n) {
        if (j == n - 1 && j != level) {
            return methodColour;
        }
        return j == level - 1 ? BELOW_TEXT : 0xFF000000;
    }

    /** What of an entry does not change with the values: its tinted cell when chosen, and its name on a line of its own. */
    private void still(Canvas g, int j, int i, float x, float y, float slot, int lines, int colour,
            boolean chosen) {
        if (chosen) {
            int shade = PyramidCurves.shade(i);
            g.stroke(shade);
            g.strokeWeight(1.5f);
            g.fill(shade & 0x00FFFFFF | CELL_TINT_ALPHA << 24);
            g.rect(x - slot / 2 + 2, y - 1, slot - 4, lines * LINE + 1, 3);
            g.noStroke();
        }
        if (lines == 3) {
            g.fill(colour);
            g.text(TextFit.shorten(g, Pyramid.name(j, i), slot - 4), x, y);
        }
    }

    /**
     * The rest of an entry, on one line or three: its name (unless on a line of its own), its
     * value at t*, and what {@link #below} says.
     */
    private void cell(Canvas g, int j, int i, float x, float y, float slot, int lines, int colour) {
        g.fill(colour);
        if (lines < 3) {
            g.text(lines == 1 ? named(j, i) + "  " + below(j, i) : named(j, i), x, y);
            if (lines == 2) {
                g.text(below(j, i), x, y + LINE);
            }
            return;
        }
        g.text(TextFit.shorten(g, values.valueText(j, i), slot - 4), x, y + LINE);
        g.text(TextFit.shorten(g, below(j, i), slot - 4), x, y + 2 * LINE);
    }
}
