package lagrange.view;

import lagrange.draw.Canvas;

/**
 * One row of a panel's table: each cell from the left of its column, the columns at fixed shares
 * of the panel's width, and each cell shortened to its column's room, so that a long number
 * never runs into the next one nor past the column's edge.
 */
public final class TableRow {

    /** Between a cell's text and the next column. */
    static final float CELL_GAP = 6;

    private TableRow() {
    }

    /**
     * Draws {@code cells} in the current font and fill from their tops at {@code top}, cell i
     * from {@code left + starts[i] * width} to the next cell's start (the last to the width);
     * an empty cell draws nothing.
     */
    public static void draw(Canvas g, String[] cells, float[] starts, float left, float top, float width) {
        g.textAlign(Canvas.LEFT, Canvas.TOP);
        for (int i = 0; i < cells.length; i++) {
            float end = i + 1 < starts.length ? starts[i + 1] : 1;
            float room = (end - starts[i]) * width - CELL_GAP;
            if (!cells[i].isEmpty()) {
                g.text(TextFit.shorten(g, cells[i], room), left + starts[i] * width, top);
            }
        }
    }
}
