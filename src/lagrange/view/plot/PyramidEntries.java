package lagrange.view.plot;

import lagrange.draw.Canvas;
import lagrange.plot.ProbeValues;
import lagrange.plot.Pyramid;
import lagrange.view.TextFit;

/**
 * The pyramid's entries as {@link PyramidPanel} lays them out, each centred between the two it
 * blends: its name, its value at t* and what is under it (its blend weight s, or in the bottom
 * row its constraint's t), on one, two or three lines. Drawn in two parts. The still part is
 * what a drag leaves alone: the chosen level's tinted cells, the names on a line of their own,
 * and every line whose numbers the last computation kept ({@link ProbeValues#valueKept}); the
 * panel keeps it in a layer. The moving part is the other lines, drawn over it each frame: while
 * one point is dragged up or down, the values of the entries that blend it, about half of them.
 * Text never overlaps another entry's (a line fits its slot), so the order of the two parts
 * leaves every pixel as one pass would draw it.
 */
final class PyramidEntries {

    /** Which lines a pass draws. */
    enum Part { STILL, MOVING }

    private static final int BELOW_TEXT = 0xFF6A6A6A;
    private static final int CELL_TINT_ALPHA = 0x38;
    private static final float ROW_GAP = 3;

    private final ProbeValues values;
    private final int level;
    private final int methodColour;
    private final int rows;
    private final int lines;
    private final float title;

    /** The entries of {@code rows} rows around {@code level}, each on {@code lines} lines, under a title {@code title} high. */
    PyramidEntries(ProbeValues values, int level, int methodColour, int rows, int lines, float title) {
        this.values = values;
        this.level = level;
        this.methodColour = methodColour;
        this.rows = rows;
        this.lines = lines;
        this.title = title;
    }

    /** The lowest row shown: rows lowest..lowest+rows-1 hold the chosen level and the one below. */
    static int lowestRow(int n, int level, int rows) {
        return Math.max(0, Math.min(level - rows / 2, n - rows));
    }

    /** A row's height for entries of {@code lines} lines. */
    static float rowHeight(int lines) {
        return lines * PyramidPanel.LINE + ROW_GAP;
    }

    /** An entry's name and its value at t*. */
    static String named(ProbeValues values, int j, int i) {
        return Pyramid.name(j, i) + " " + values.valueText(j, i);
    }

    /** Under an entry: its blend weight s; in the bottom row, the constraint's t, so that every P_i is read with its t_i. */
    static String below(ProbeValues values, int j, int i) {
        return j > 0 ? "s " + values.blendText(j, i) : "t " + values.nodeText(i);
    }

    private boolean belowKept(int j, int i) {
        return j > 0 ? values.blendKept(j, i) : values.nodeKept(i);
    }

    /**
     * What the still part is drawn from beyond the layout: per shown entry, its value's text and
     * the text under it where kept, else null (then the moving part draws that line).
     */
    String[] keptTexts() {
        int n = values.n();
        int lowest = lowestRow(n, level, rows);
        String[] kept = new String[2 * n * rows];
        int k = 0;
        for (int j = lowest; j < lowest + rows; j++) {
            for (int i = 0; i + j < n; i++) {
                kept[k++] = values.valueKept(j, i) ? values.valueText(j, i) : null;
                kept[k++] = belowKept(j, i) ? (j > 0 ? values.blendText(j, i) : values.nodeText(i)) : null;
            }
        }
        return kept;
    }

    /** The shown rows' entries, their part {@code part}, the panel's corner at (left, top). */
    void draw(Canvas g, float left, float top, float width, Part part) {
        int n = values.n();
        float slot = (width - 2 * PyramidPanel.MARGIN) / n;
        g.textFont(PyramidPanel.SMALL);
        int lowest = lowestRow(n, level, rows);
        int highest = lowest + rows - 1;
        float rowsTop = top + PyramidPanel.MARGIN + title;
        g.textAlign(Canvas.CENTER, Canvas.TOP);
        for (int j = highest; j >= lowest; j--) {
            float y = rowsTop + (highest - j) * rowHeight(lines);
            for (int i = 0; i + j < n; i++) {
                float x = left + PyramidPanel.MARGIN + slot * (i + j / 2f + 0.5f);
                if (part == Part.STILL) {
                    cell(g, j, i, x, y, slot);
                }
                g.fill(textColour(j, n));
                lines(g, j, i, x, y, slot, part);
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

    /** What of an entry never changes with the values: its tinted cell when chosen, and its name on a line of its own. */
    private void cell(Canvas g, int j, int i, float x, float y, float slot) {
        if (j == level) {
            int shade = PyramidCurves.shade(i);
            g.stroke(shade);
            g.strokeWeight(1.5f);
            g.fill(shade & 0x00FFFFFF | CELL_TINT_ALPHA << 24);
            g.rect(x - slot / 2 + 2, y - 1, slot - 4, lines * PyramidPanel.LINE + 1, 3);
            g.noStroke();
        }
        if (lines == 3) {
            g.fill(textColour(j, values.n()));
            g.text(TextFit.shorten(g, Pyramid.name(j, i), slot - 4), x, y);
        }
    }

    /**
     * An entry's lines of numbers, those of {@code part}: on one line its name, value and what
     * is under it; on two, name and value over what is under; on three, each shortened to the
     * slot below the name.
     */
    private void lines(Canvas g, int j, int i, float x, float y, float slot, Part part) {
        boolean valueKept = values.valueKept(j, i);
        boolean belowKept = belowKept(j, i);
        if (lines == 1) {
            if (inPart(part, valueKept && belowKept)) {
                g.text(named(values, j, i) + "  " + below(values, j, i), x, y);
            }
            return;
        }
        if (inPart(part, valueKept)) {
            g.text(lines == 2 ? named(values, j, i)
                    : TextFit.shorten(g, values.valueText(j, i), slot - 4), x, lines == 2 ? y : y + PyramidPanel.LINE);
        }
        if (inPart(part, belowKept)) {
            String under = below(values, j, i);
            g.text(lines == 2 ? under : TextFit.shorten(g, under, slot - 4), x, y + (lines - 1) * PyramidPanel.LINE);
        }
    }

    /** Whether a line the last computation kept (or not) belongs to {@code part}. */
    private static boolean inPart(Part part, boolean kept) {
        return kept == (part == Part.STILL);
    }
}
