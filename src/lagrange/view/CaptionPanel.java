package lagrange.view;

import java.util.List;
import lagrange.draw.Canvas;

/**
 * A lesson page's caption in the column: its title, what to see and what to try, and its answer
 * once revealed (or the key that reveals it). While an answer made of the Lagrange weights
 * waits, the column's other panels keep their weights back ({@link Panel#withholdsWeights}).
 */
final class CaptionPanel implements Panel {

    static final int MOST_LINES = 12;
    static final int ANSWER_COLOUR = 0xFF1040A0;
    static final int HINT_COLOUR = 0xFF707070;
    private static final float LINE = 18;
    private static final float MARGIN = 6;

    private final String title;
    private final String caption;
    private final String reveal;
    private final boolean revealed;
    private final boolean weightsWait;
    private final Fonts fonts;

    CaptionPanel(String title, String caption, String reveal, boolean revealed, boolean weightsWait, Fonts fonts) {
        this.title = title;
        this.caption = caption;
        this.reveal = reveal;
        this.revealed = revealed;
        this.weightsWait = weightsWait;
        this.fonts = fonts;
    }

    @Override
    public boolean withholdsWeights() {
        return weightsWait;
    }

    private List<String> lines(Canvas g, String text, float width) {
        g.textFont(fonts.text);
        return text.isEmpty() ? List.of() : TextFit.wrap(g, text, MOST_LINES, width - 2 * MARGIN);
    }

    /** The title in the heading's face, on at most two lines. */
    private List<String> titleLines(Canvas g, float width) {
        g.textFont(fonts.heading);
        return TextFit.wrap(g, title, 2, width - 2 * MARGIN);
    }

    @Override
    public float height(Canvas g, float width) {
        int lines = titleLines(g, width).size() + lines(g, caption, width).size() + lines(g, reveal, width).size();
        return MARGIN + lines * LINE + (reveal.isEmpty() ? 0 : LINE / 2) + MARGIN;
    }

    /** Each line's descent ends above the next baseline's ascent: whole lines are a count of {@link #LINE}s. */
    @Override
    public float wholeLinesIn(Canvas g, float width, float room) {
        int above = titleLines(g, width).size() + lines(g, caption, width).size();
        int all = above + lines(g, reveal, width).size();
        float shown = 0;
        for (int line = 1; line <= all; line++) {
            float bottom = MARGIN + line * LINE + (line > above ? LINE / 2 : 0);
            if (bottom > room) {
                break;
            }
            shown = bottom;
        }
        return shown;
    }

    @Override
    public void draw(Canvas g, float left, float top, float width) {
        g.textAlign(Canvas.LEFT, Canvas.BASELINE);
        g.fill(0);
        float y = top + MARGIN - 4;
        for (String line : titleLines(g, width)) {
            y += LINE;
            g.text(line, left + MARGIN, y);
        }
        for (String line : lines(g, caption, width)) {
            y += LINE;
            g.text(line, left + MARGIN, y);
        }
        y += LINE / 2;
        g.fill(revealed ? ANSWER_COLOUR : HINT_COLOUR);
        for (String line : lines(g, reveal, width)) {
            y += LINE;
            g.text(line, left + MARGIN, y);
        }
    }
}
