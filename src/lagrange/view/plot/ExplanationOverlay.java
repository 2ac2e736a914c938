package lagrange.view.plot;

import lagrange.mode.Area;
import lagrange.plot.Explanation;
import lagrange.plot.Explanations;
import lagrange.plot.FunctionPlot;
import lagrange.plot.Pyramid;
import lagrange.view.Fonts;
import lagrange.view.NumberedDisk;
import lagrange.view.Panel;
import lagrange.draw.Canvas;

/**
 * The function plot's explanation ('e'): the key idea's curves and the probe at t* (when the
 * pyramid does not draw it already) in the stage, and the explanation's panel for the column,
 * beside or below the stage.
 */
final class ExplanationOverlay {

    private ExplanationOverlay() {
    }

    /** The shown explanation's panel, or null when none is shown: for the column. */
    static Panel panel(FunctionPlot plot, Fonts fonts) {
        return ExplanationPanel.of(plot.explanations(), fonts);
    }

    /** The key idea's G, B and R, under the points; nothing for the other explanations. */
    static void drawCurves(Canvas g, FunctionPlot plot) {
        Explanations explanations = plot.explanations();
        if (explanations.shown() == Explanation.KEY_IDEA && explanations.problem().isEmpty()) {
            KeyIdeaCurves.drawCurves(g, explanations.keyIdea());
        }
    }

    /**
     * The probe (when the pyramid does not draw it already) and the key idea's values at it, in
     * the stage, its labels in the body face; the panel is in the column ({@link #panel}).
     */
    static void drawAtProbe(Canvas g, FunctionPlot plot, Fonts fonts) {
        Explanations explanations = plot.explanations();
        if (explanations.shown() == Explanation.OFF) {
            return;
        }
        Pyramid pyramid = plot.pyramid();
        Area area = plot.area();
        float top = (float) area.top() - NumberedDisk.DIAMETER / 2;
        float bottom = (float) area.bottom() + NumberedDisk.DIAMETER / 2;
        g.textFont(fonts.text);
        if (!pyramid.isShown()) {
            PyramidCurves.drawProbe(g, pyramid, top, bottom, false);
        }
        if (explanations.shown() == Explanation.KEY_IDEA && explanations.problem().isEmpty()) {
            KeyIdeaCurves.drawAtProbe(g, explanations.keyIdea(), explanations.probe(), top, bottom);
        }
    }
}
