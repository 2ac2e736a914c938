package lagrange.view.samples;

import java.util.ArrayList;
import java.util.List;
import lagrange.draw.Canvas;
import lagrange.mode.Decimals;
import lagrange.mode.Words;
import lagrange.samples.FunctionSamples;
import lagrange.samples.SampledPolynomial;
import lagrange.view.Fonts;
import lagrange.view.Panel;
import lagrange.view.TextFit;
import lagrange.view.plot.FunctionPlotView;

/**
 * The samples mode's figures, for the column beside it: f, the nodes and their count, the
 * polynomial's degree and method, the largest error |P - f| and where it is, the nodes' Lebesgue
 * constant and what it means, and how many samples were dragged off f. The figures are the
 * status line's, written as it writes them ({@link FunctionSamples#figure}), each on a line of
 * its own, wrapped to the column's width.
 */
final class SamplesFiguresPanel implements Panel {

    static final float MARGIN = 6;
    static final float TITLE_LINE = 20;
    static final float LINE = 17;
    static final int NOTE_COLOUR = 0xFF6A6A6A;

    private final FunctionSamples samples;
    private final Fonts fonts;

    SamplesFiguresPanel(FunctionSamples samples, Fonts fonts) {
        this.samples = samples;
        this.fonts = fonts;
    }

    /** One line of figures and its colour. */
    private record Line(String text, int colour) {
    }

    /** The figures' lines, before wrapping. */
    private List<Line> figures() {
        SampledPolynomial p = samples.polynomial();
        List<Line> lines = new ArrayList<>();
        lines.add(new Line(Words.count(samples.n(), samples.nodeSet().title() + " node") + " on [-1, 1]", 0xFF000000));
        lines.add(new Line("P: degree " + (samples.n() - 1) + ", " + samples.method().label(),
                FunctionPlotView.colour(samples.method())));
        lines.add(new Line("max |P(x) - f(x)| = " + FunctionSamples.figure(p.maxError()) + " at x = "
                + Decimals.fixed(p.maxErrorX(), 2).replace("-0.00", "0.00"), 0xFF000000));
        lines.add(new Line("over the " + samples.columns().length + " plotted columns", NOTE_COLOUR));
        lines.add(new Line("Lebesgue constant " + FunctionSamples.figure(p.lebesgue()), 0xFF000000));
        lines.add(new Line("noise on a sample grows in P by up to this factor", NOTE_COLOUR));
        int dragged = samples.dragged();
        if (dragged > 0) {
            lines.add(new Line(Words.count(dragged, "sample") + " dragged off f: noise on " + (dragged == 1 ? "its datum"
                    : "their data"), 0xFF000000));
        }
        return lines;
    }

    /** The lines wrapped to the width, each keeping its colour. */
    private List<Line> wrapped(Canvas g, float width) {
        g.textFont(fonts.text);
        List<Line> out = new ArrayList<>();
        for (Line line : figures()) {
            for (String part : TextFit.wrap(g, line.text(), Integer.MAX_VALUE, width - 2 * MARGIN)) {
                out.add(new Line(part, line.colour()));
            }
        }
        return out;
    }

    @Override
    public float height(Canvas g, float width) {
        return MARGIN + TITLE_LINE + LINE * wrapped(g, width).size() + MARGIN;
    }

    @Override
    public void draw(Canvas g, float left, float top, float width) {
        float x = left + MARGIN;
        g.textAlign(Canvas.LEFT, Canvas.TOP);
        g.textFont(fonts.heading);
        g.fill(0);
        g.text(TextFit.shorten(g, "f(x) = " + samples.function().formula(), width - 2 * MARGIN), x, top + MARGIN);
        float y = top + MARGIN + TITLE_LINE;
        for (Line line : wrapped(g, width)) {
            g.fill(line.colour());
            g.text(line.text(), x, y);
            y += LINE;
        }
    }
}
