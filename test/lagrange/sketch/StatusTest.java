package lagrange.sketch;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import lagrange.AnimationModel;
import lagrange.FunctionPlot;
import lagrange.SubdivisionCurve;
import org.junit.jupiter.api.Test;

/** Each view's status line says what the issue asks the window to show. */
class StatusTest {

    @Test
    void thePlotSaysWhichMethodDrawsInThatMethodsColour() {
        FunctionPlot plot = new FunctionPlot(Sketch.SIZE, Sketch.SIZE);
        FunctionPlotView view = new FunctionPlotView(plot, Offscreen.FONTS);
        assertTrue(view.status().contains("method: recursive"), view.status());
        assertEquals(FunctionPlotView.RECURSIVE_COLOUR, view.statusColour());
        plot.key('i', 0, 0);
        plot.key('2', 0, 0);
        assertTrue(view.status().contains("method: iterative"), view.status());
        assertTrue(view.status().contains("n = 5 points"), view.status());
        assertTrue(view.status().contains("selected: 2"), view.status());
        assertEquals(FunctionPlotView.ITERATIVE_COLOUR, view.statusColour());
    }

    @Test
    void theCurveShowsItsLevel() {
        SubdivisionCurve curve = new SubdivisionCurve(Sketch.SIZE, Sketch.SIZE);
        SubdivisionCurveView view = new SubdivisionCurveView(curve, Offscreen.FONTS);
        curve.press(100, 100);
        curve.release();
        curve.press(300, 300);
        curve.release();
        curve.key('R', 0, 0);
        curve.key('R', 0, 0);
        assertTrue(view.status().contains("subdivision level: 5 of 8"), view.status());
        assertTrue(view.status().contains("2 points, 33 on the curve"), view.status());
    }

    @Test
    void theAnimationShowsItsSchemeTimeAndPlayback() {
        AnimationModel animation = new AnimationModel(Sketch.SIZE, Sketch.SIZE);
        AnimationView view = new AnimationView(animation, Offscreen.FONTS);
        assertTrue(view.status().startsWith("no keyframes yet"), view.status());
        for (int k = 0; k < 5; k++) {
            animation.press(100 + 80 * k, 200 + 40 * (k % 2));
            animation.release();
        }
        assertTrue(view.status().contains("global: the polynomial through all 5 keyframes"), view.status());
        animation.key('g', 0, 0);
        animation.key('2', 0, 0);
        assertTrue(view.status().contains("local: the polynomial through the 4 keyframes around t"), view.status());
        assertTrue(view.status().contains("t = 2.00 s   paused"), view.status());
        animation.key(' ', 0, 0);
        assertTrue(view.status().endsWith("playing"), view.status());
    }
}
