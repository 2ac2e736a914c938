package lagrange.view;

import java.util.List;
import lagrange.draw.Face;
import lagrange.draw.Canvas;

/**
 * A message too long for the stage's one message line (why a file did not open, why an edit was
 * refused), wrapped to the column's width in the messages' colour.
 */
final class MessagePanel implements Panel {

    static final int MOST_LINES = 8;
    private static final float LINE = 17;
    private static final float MARGIN = 6;

    private final String text;
    private final Face font;

    MessagePanel(String text, Face font) {
        this.text = text;
        this.font = font;
    }

    private List<String> lines(Canvas g, float width) {
        g.textFont(font);
        return TextFit.wrap(g, text, MOST_LINES, width - 2 * MARGIN);
    }

    @Override
    public float height(Canvas g, float width) {
        return lines(g, width).size() * LINE + 2 * MARGIN;
    }

    @Override
    public void draw(Canvas g, float left, float top, float width) {
        List<String> lines = lines(g, width);
        g.fill(Header.MESSAGE_COLOUR);
        g.textAlign(Canvas.LEFT, Canvas.BASELINE);
        for (int i = 0; i < lines.size(); i++) {
            g.text(lines.get(i), left + MARGIN, top + MARGIN + LINE * (i + 1) - 4);
        }
    }
}
