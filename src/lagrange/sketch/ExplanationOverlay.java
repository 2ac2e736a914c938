package lagrange.sketch;

import lagrange.mode.Area;
import lagrange.plot.Explanation;
import lagrange.plot.Explanations;
import lagrange.plot.FunctionPlot;
import lagrange.plot.Pyramid;
import processing.core.PFont;
import processing.core.PGraphics;

/**
 * The function plot's explanation ('e'), drawn into the plot: the key idea's curves in stage
 * coordinates, the probe at t* (when the pyramid does not draw it already), and the
 * explanation's {@link TextPanel}. In the square window the panel goes across the stage on the
 * half the pyramid's panel would take, the one the selected point leaves free (or the other half
 * if only that one covers no point), next to the pyramid's panel when that is shown; a layout with a side column calls {@link #panel} and
 * draws the panel there instead.
 */
final class ExplanationOverlay {

    /** The face of the probe's labels, the window's text face. */
    private static final PFont LABELS = new PFont(new java.awt.Font(java.awt.Font.SANS_SERIF, java.awt.Font.PLAIN, 13), true);

    private ExplanationOverlay() {
    }

    /** The shown explanation's panel, or null when none is shown: for a layout to place. */
    static TextPanel panel(FunctionPlot plot) {
        return ExplanationPanel.of(plot.explanations());
    }

    /** The key idea's G, B and R, under the points; nothing for the other explanations. */
    static void drawCurves(PGraphics g, FunctionPlot plot) {
        Explanations explanations = plot.explanations();
        if (explanations.shown() == Explanation.KEY_IDEA && explanations.problem().isEmpty()) {
            KeyIdeaCurves.drawCurves(g, explanations.keyIdea());
        }
    }

    /**
     * The probe, the key idea's values at it, and the panel across the stage on the free half
     * (after the pyramid's panel there, if shown).
     */
    static void drawPanel(PGraphics g, FunctionPlot plot) {
        TextPanel panel = panel(plot);
        if (panel == null) {
            return;
        }
        Explanations explanations = plot.explanations();
        Pyramid pyramid = plot.pyramid();
        Area area = plot.area();
        float top = (float) area.top() - NumberedDisk.DIAMETER / 2;
        float bottom = (float) area.bottom() + NumberedDisk.DIAMETER / 2;
        boolean above = pyramid.panelAbove(plot.selected());
        g.textFont(LABELS);
        if (!pyramid.isShown()) {
            PyramidCurves.drawProbe(g, pyramid, top, bottom, above);
        }
        if (explanations.shown() == Explanation.KEY_IDEA && explanations.problem().isEmpty()) {
            KeyIdeaCurves.drawAtProbe(g, explanations.keyIdea(), explanations.probe(), top, bottom);
        }
        float taken = pyramid.isShown() && pyramid.hasPolynomial() ? PyramidPanel.height(pyramid.atProbe().n()) : 0;
        float height = panel.height(g, g.width);
        // alone, the panel takes the other half when the pyramid's half would hide a point and that one hides none
        if (taken == 0 && covers(plot, top, bottom, height, above) && !covers(plot, top, bottom, height, !above)) {
            above = !above;
        }
        panel.draw(g, 0, above ? top + taken : bottom - taken - height, g.width, height);
    }

    /** Whether a panel of {@code height} at the top (or bottom) of the area would lie over a point's disk. */
    static boolean covers(FunctionPlot plot, float top, float bottom, float height, boolean above) {
        float from = above ? top : bottom - height;
        for (int i = 0; i < plot.n(); i++) {
            double y = plot.y(i);
            if (y + NumberedDisk.DIAMETER / 2 > from && y - NumberedDisk.DIAMETER / 2 < from + height) {
                return true;
            }
        }
        return false;
    }
}
