package lagrange.view;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import lagrange.draw.Canvas;
import lagrange.plot.FunctionPlot;
import lagrange.view.plot.FunctionPlotView;
import lagrange.window.Layout;
import org.junit.jupiter.api.Test;

/**
 * Titles and formulas are never cut or broken (issue 27, item 8): no panel's title ends in an
 * ellipsis ("Key idea for n = 3: blend two linear interpolati..."), and a formula wraps between
 * its terms, never inside a parenthesis or after an operator ("(t -" over "t0)").
 */
class FormulaWrapTest {

    /** The key idea's caption, as the lesson writes it. */
    private static final String KEY_IDEA = "G(t) is the line through P0 and P1 (green), B(t) through P1 and P2 (blue);"
            + " R(t) = G(t) + f(t) (B(t) - G(t)) (red) with f(t) = (t - t0)/(t2 - t0). Drag point 1.";

    private static boolean balanced(String line) {
        int depth = 0;
        for (char c : line.toCharArray()) {
            depth += c == '(' ? 1 : c == ')' ? -1 : 0;
            if (depth < 0) {
                return false;
            }
        }
        return depth == 0;
    }

    @Test
    void aFormulaWrapsBetweenItsTermsAtEveryWidth() {
        processing.core.PGraphics offscreen = Offscreen.canvas();
        offscreen.beginDraw();
        Canvas g = Offscreen.on(offscreen);
        g.textFont(Offscreen.FONTS.text);
        for (float width = 200; width <= 560; width += 10) {
            List<String> lines = TextFit.wrap(g, KEY_IDEA, 20, width);
            assertEquals(KEY_IDEA, String.join(" ", lines), "nothing lost at " + width);
            for (String line : lines) {
                assertTrue(balanced(line), "at " + width + ": \"" + line + "\" in " + lines);
                assertFalse(line.matches(".*[-+*/=]$"), "at " + width + ": \"" + line + "\" ends after an operator");
            }
        }
    }

    @Test
    void breaksFallOutsideParenthesesAndAfterNoOperator() {
        String formula = "R(t) = G(t) + f(t) (B(t) - G(t))";
        assertEquals(18, TextFit.lastBreakBetweenTerms(formula, formula.length() - 1), "before (B(t) - G(t))");
        assertEquals(11, TextFit.lastBreakBetweenTerms(formula, 13), "before '+', not after it");
        assertEquals(-1, TextFit.lastBreakBetweenTerms("(t - t0)", 7), "inside the parenthesis only");
    }

    /** Every text the column of this frame draws, at both sizes. */
    private static List<String> columnTexts(Frame.Content content) {
        List<String> texts = new ArrayList<>();
        for (int[] size : new int[][] {{600, 600}, {1920, 1080}}) {
            DrawnScene scene = DrawnScene.of(content, size[0], size[1]);
            Frame frame = new Frame(Offscreen.HEADER, Offscreen.FONTS);
            Layout layout = frame.layout(scene, content);
            for (DrawnScene.Text text : scene.texts) {
                boolean inColumn = layout.wide() ? text.left() >= layout.columnX() : text.top() >= layout.columnY();
                if (inColumn) {
                    texts.add(size[0] + " x " + size[1] + ": " + text.text());
                }
            }
        }
        return texts;
    }

    @Test
    void noPanelOfTheLessonOrOfAnExplanationIsCutWithAnEllipsis() {
        List<String> cut = new ArrayList<>();
        new ShownPages().eachLessonPage(page -> {
            page.presenter.toggleReveal();
            columnTexts(page.content()).stream().filter(t -> t.contains(TextFit.ELLIPSIS)).forEach(cut::add);
        });
        FunctionPlot plot = new FunctionPlot(Layout.STAGE, Layout.STAGE);
        for (int t = 100; t <= 300; t += 100) {
            plot.key('.', t, 200 + t / 2);
        }
        plot.key('v', 0, 0);
        View view = new FunctionPlotView(plot, Offscreen.FONTS);
        for (int explanation = 0; explanation < 5; explanation++) {
            columnTexts(new Frame.Content(view, 0, 4, "", List.of())).stream()
                    .filter(t -> t.contains(TextFit.ELLIPSIS)).forEach(cut::add);
            plot.key('e', 0, 0);
        }
        assertTrue(cut.isEmpty(), String.join("\n", cut));
    }
}
