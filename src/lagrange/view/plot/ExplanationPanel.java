package lagrange.view.plot;

import java.util.ArrayList;
import java.util.List;
import lagrange.plot.Explanations;
import lagrange.plot.IterationTrace;
import lagrange.plot.KeyIdea;
import lagrange.plot.RecursionTrace;
import lagrange.view.Fonts;
import lagrange.view.Panel;
import lagrange.view.TextFit;
import lagrange.draw.Canvas;

/**
 * The text of one of the lesson's explanations ({@link Explanations}): a title, the lecture's
 * code where the slide shows code (in a fixed-width face, each line shortened, never wrapped,
 * so that its indentation stays), and the lines the model computed, wrapped to the width given,
 * each in its colour (the key idea's G, B and R lines in their curves' colours).
 */
final class ExplanationPanel implements Panel {

    static final float MARGIN = 6;
    /** A line of the body text ({@link Fonts#BODY} units) with its leading. */
    static final float LINE = 17;
    /** The title's line, in the heading's face. */
    static final float TITLE_LINE = 20;
    /** A line of the code, in its 11-unit face; half of one sets the code apart from the lines after it. */
    static final float CODE_LINE = 14;
    static final int CODE_COLOUR = 0xFF203060;
    static final int TEXT_COLOUR = 0xFF000000;

    private final Fonts fonts;
    private final String title;
    private final List<String> code;
    private final List<String> lines;
    private final int[] colours;

    /** A panel in these faces; {@code colours[i]} colours line i (lines beyond it are black). */
    ExplanationPanel(Fonts fonts, String title, List<String> code, List<String> lines, int... colours) {
        this.fonts = fonts;
        this.title = title;
        this.code = code;
        this.lines = lines;
        this.colours = colours;
    }

    /** The panel of the explanation {@code explanations} shows, or null when it shows none. */
    static ExplanationPanel of(Explanations explanations, Fonts fonts) {
        String problem = explanations.problem();
        String title = switch (explanations.shown()) {
            case OFF -> null;
            case KEY_IDEA -> "Key idea for n = 3: blend two linear interpolations";
            case UNIQUENESS -> "Uniqueness of Lagrange interpolation, checked at every sample";
            case RECURSIVE -> "Recursive implementation";
            case ITERATIVE -> "Iterative implementation";
        };
        if (title == null) {
            return null;
        }
        List<String> code = switch (explanations.shown()) {
            case RECURSIVE -> RecursionTrace.CODE;
            case ITERATIVE -> IterationTrace.CODE;
            default -> List.of();
        };
        if (!problem.isEmpty()) {
            return new ExplanationPanel(fonts, title, code, List.of(problem));
        }
        double t = explanations.probe();
        return switch (explanations.shown()) {
            case KEY_IDEA -> {
                KeyIdea idea = explanations.keyIdea();
                yield new ExplanationPanel(fonts, title, code, idea.lines(t), KeyIdeaCurves.G_COLOUR, KeyIdeaCurves.B_COLOUR,
                        KeyIdeaCurves.R_COLOUR);
            }
            case UNIQUENESS -> new ExplanationPanel(fonts, title, code, explanations.uniqueness().lines());
            case RECURSIVE -> new ExplanationPanel(fonts, title, code, explanations.recursion().lines());
            default -> new ExplanationPanel(fonts, title, code, explanations.iteration().lines());
        };
    }

    @Override
    public float height(Canvas g, float width) {
        return MARGIN + TITLE_LINE * titleLines(g, width).size() + codeHeight() + LINE * wrapped(g, width).size() + MARGIN;
    }

    /** The title wrapped in the heading's face, never cut: a title says what the panel explains. */
    private List<String> titleLines(Canvas g, float width) {
        g.textFont(fonts.heading);
        return TextFit.wrap(g, title, Integer.MAX_VALUE, width - 2 * MARGIN);
    }

    /** Lines are drawn from their tops, each face's line taller than its glyphs: whole lines end at their line's bottom. */
    @Override
    public float wholeLinesIn(Canvas g, float width, float room) {
        float bottom = MARGIN + TITLE_LINE * titleLines(g, width).size();
        if (bottom > room) {
            return 0;
        }
        for (int i = 0; i < code.size(); i++) {
            if (bottom + CODE_LINE > room) {
                return bottom;
            }
            bottom += CODE_LINE;
        }
        bottom += code.isEmpty() ? 0 : CODE_LINE / 2;
        int fit = (int) Math.max(0, Math.floor((room - bottom) / LINE));
        return bottom + LINE * Math.min(fit, wrapped(g, width).size());
    }

    private float codeHeight() {
        return code.isEmpty() ? 0 : CODE_LINE * (code.size() + 0.5f);
    }

    /** The computed lines wrapped to the width, each with the colour of the line it came from. */
    private List<Part> wrapped(Canvas g, float width) {
        g.textFont(fonts.text);
        List<Part> out = new ArrayList<>();
        for (int i = 0; i < lines.size(); i++) {
            int colour = i < colours.length ? colours[i] : TEXT_COLOUR;
            for (String part : TextFit.wrap(g, lines.get(i), Integer.MAX_VALUE, width - 2 * MARGIN)) {
                out.add(new Part(part, colour));
            }
        }
        return out;
    }

    @Override
    public void draw(Canvas g, float left, float top, float width) {
        draw(g, left, top, width, height(g, width));
    }

    /** Draws the panel into the rectangle (x, y, w, h): its lines, none past w. */
    void draw(Canvas g, float x, float y, float w, float h) {
        g.textAlign(Canvas.LEFT, Canvas.TOP);
        float room = w - 2 * MARGIN;
        float line = y + MARGIN;
        g.fill(TEXT_COLOUR);
        for (String titleLine : titleLines(g, w)) {
            g.text(titleLine, x + MARGIN, line);
            line += TITLE_LINE;
        }
        g.textFont(fonts.code);
        g.fill(CODE_COLOUR);
        for (String codeLine : code) {
            g.text(TextFit.shorten(g, codeLine, room), x + MARGIN, line);
            line += CODE_LINE;
        }
        line += code.isEmpty() ? 0 : CODE_LINE / 2;
        for (Part part : wrapped(g, w)) {
            if (line + LINE > y + h) {
                break; // a rectangle lower than height() asked for cuts the text, never spills it
            }
            g.fill(part.colour());
            g.text(part.text(), x + MARGIN, line);
            line += LINE;
        }
    }

    /** One wrapped line and its colour. */
    private record Part(String text, int colour) {
    }
}
