package lagrange.plot;

import lagrange.Neville.Method;

/**
 * What each key does in Part A, as the help line lists them: digits select, ',' and '.' take a
 * point away or add one, 'r' and 'i' pick Neville's method, 'v' and 't' show the pyramid and hold
 * its probe, 'e' steps through the explanations. Upper case means the same where Shift or Caps
 * Lock would give nothing else.
 */
final class PlotKeys {

    private PlotKeys() {
    }

    /** Does what {@code key} asks of the plot; returns what the plot should say ("" for nothing). */
    static String type(FunctionPlot plot, char key, double mouseX, double mouseY) {
        if (key >= '0' && key <= '9') {
            return plot.select(key - '0');
        }
        switch (key) {
            case 'r', 'R' -> plot.use(Method.RECURSIVE);
            case 'i', 'I' -> plot.use(Method.ITERATIVE);
            case 'v' -> plot.pyramid().toggle();
            case 't', 'T' -> {
                if (!plot.pyramid().isShown()) {
                    return "t holds the probe t* of Neville's pyramid: press v to show it";
                }
                plot.pyramid().toggleHold();
            }
            case 'e', 'E' -> {
                return plot.explanations().next();
            }
            case ',' -> {
                int n = plot.n();
                plot.use(n - 1);
                return n == 1 ? "at least one point: through one point the polynomial is a constant" : "";
            }
            case '.' -> {
                return plot.more(mouseX, mouseY);
            }
            default -> {
                // a key of another mode, or none: nothing happens
            }
        }
        return "";
    }
}
