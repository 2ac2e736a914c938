package lagrange.sketch;

import java.awt.Font;
import lagrange.plot.ProbeValues;
import lagrange.plot.Pyramid;
import processing.core.PConstants;
import processing.core.PFont;
import processing.core.PGraphics;

/**
 * The pyramid of values at t*, laid out as the lecture draws it: the n constraints' values in
 * the bottom row, each higher entry centred between the two it blends, named in Goldman's
 * notation with its value and its blend weight s; under each constraint its Lagrange weight.
 * The chosen level's entries carry their curves' shades. Past {@link #MOST_ROWS} rows only those
 * around the chosen level are shown, so that ten points stay readable.
 */
final class PyramidPanel {

    /** Ten cells in a row of 588 pixels leave each about 58: a 10-pixel face fits "-0.1667". */
    private static final PFont SMALL = new PFont(new Font(Font.SANS_SERIF, Font.PLAIN, 10), true);
    static final int MOST_ROWS = 5;
    static final float MARGIN = 6;
    private static final float LINE = 11;
    private static final float ROW_GAP = 3;
    static final int BACKGROUND = 0xF0FFFFFF;
    private static final int BELOW_TEXT = 0xFF6A6A6A;
    private static final int CELL_TINT_ALPHA = 0x38;

    private PyramidPanel() {
    }

    /** The lowest row shown: rows lowest..lowest+MOST_ROWS-1 hold the chosen level and the one below. */
    static int lowestRow(int n, int level) {
        return Math.max(0, Math.min(level - MOST_ROWS / 2, n - MOST_ROWS));
    }

    /** The panel's height for n points: a title, the rows shown, two lines of weights. */
    static float height(int n) {
        int rows = Math.min(n, MOST_ROWS);
        return MARGIN + LINE + rows * (3 * LINE + ROW_GAP) + 2 * LINE + MARGIN;
    }

    /** Draws the panel with its top at {@code top}, across the window. */
    static void draw(PGraphics g, ProbeValues values, int level, int methodColour, float top) {
        int n = values.n();
        float slot = (g.width - 2 * MARGIN) / n;
        g.noStroke();
        g.fill(BACKGROUND);
        g.rect(0, top, g.width, height(n));
        g.textFont(SMALL);
        g.fill(0);
        g.textAlign(PConstants.LEFT, PConstants.TOP);
        g.text("Neville's pyramid at t* = " + lagrange.plot.ShortNumbers.decimal(values.t()) + ", level " + level
                + " of " + (n - 1) + "; s = (t* - ti) / (ti+j - ti); under each Pi: its weight wi(t*), sum "
                + lagrange.plot.ShortNumbers.decimal(values.weightSum()), MARGIN, top + MARGIN);

        int lowest = lowestRow(n, level);
        int highest = Math.min(n - 1, lowest + MOST_ROWS - 1);
        float rowsTop = top + MARGIN + LINE;
        g.textAlign(PConstants.CENTER, PConstants.TOP);
        for (int j = highest; j >= lowest; j--) {
            float y = rowsTop + (highest - j) * (3 * LINE + ROW_GAP);
            for (int i = 0; i + j < n; i++) {
                float x = MARGIN + slot * (i + j / 2f + 0.5f);
                cell(g, values, j, i, x, y, slot, textColour(j, level, n, methodColour), j == level);
            }
        }
        float weightsTop = rowsTop + (highest - lowest + 1) * (3 * LINE + ROW_GAP);
        g.fill(0);
        for (int i = 0; i < n; i++) {
            float x = MARGIN + slot * (i + 0.5f);
            // the fraction beside the name, the decimal below: each line fits a tenth of the window
            g.text(("w" + i + " " + values.weightFraction(i)).trim(), x, weightsTop);
            g.text(values.weightText(i), x, weightsTop + LINE);
        }
    }

    /** The apex in the polynomial's colour, the level below greyed as its curves are, the rest black. */
    private static int textColour(int j, int level, int n, int methodColour) {
        if (j == n - 1 && j != level) {
            return methodColour;
        }
        return j == level - 1 ? BELOW_TEXT : 0xFF000000;
    }

    /** One entry: its name, its value at t*, and (above the bottom row) its blend weight s. */
    private static void cell(PGraphics g, ProbeValues values, int j, int i, float x, float y, float slot,
            int colour, boolean chosen) {
        if (chosen) {
            int shade = PyramidCurves.shade(i);
            g.stroke(shade);
            g.strokeWeight(1.5f);
            g.fill(shade & 0x00FFFFFF | CELL_TINT_ALPHA << 24);
            g.rect(x - slot / 2 + 2, y - 1, slot - 4, 3 * LINE + 1, 3);
            g.noStroke();
        }
        g.fill(colour);
        g.text(Pyramid.name(j, i), x, y);
        g.text(values.valueText(j, i), x, y + LINE);
        if (j > 0) {
            g.text("s " + values.blendText(j, i), x, y + 2 * LINE);
        }
    }
}
