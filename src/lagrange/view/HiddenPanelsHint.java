package lagrange.view;

import lagrange.draw.Canvas;
import lagrange.draw.Face;

/**
 * The one line that stands in the column for the mode's panels while 'h' hides them: how to
 * bring them back, so that a column is never blank with no word of why.
 */
final class HiddenPanelsHint implements Panel {

    static final String TEXT = "h: show the mode's panels";
    static final int COLOUR = 0xFF6A6A6A;
    private static final float LINE = 17;
    private static final float MARGIN = 6;

    private final Face font;

    HiddenPanelsHint(Face font) {
        this.font = font;
    }

    @Override
    public float height(Canvas g, float width) {
        return LINE + 2 * MARGIN;
    }

    @Override
    public void draw(Canvas g, float left, float top, float width) {
        g.textFont(font);
        g.fill(COLOUR);
        g.textAlign(Canvas.LEFT, Canvas.TOP);
        g.text(TextFit.shorten(g, TEXT, width - 2 * MARGIN), left + MARGIN, top + MARGIN);
    }
}
