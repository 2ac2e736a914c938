package lagrange.view;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import lagrange.animation.AnimationModel;
import lagrange.curve.SubdivisionCurve;
import lagrange.plot.FunctionPlot;
import lagrange.view.animation.AnimationView;
import lagrange.view.curve.SubdivisionCurveView;
import lagrange.view.plot.FunctionPlotView;
import lagrange.window.Layout;
import org.junit.jupiter.api.Test;

/** Each view's status line says what the issue asks the window to show. */
class StatusTest {

    @Test
    void thePlotSaysWhichMethodDrawsInThatMethodsColour() {
        FunctionPlot plot = new FunctionPlot(Layout.STAGE, Layout.STAGE);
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
        SubdivisionCurve curve = new SubdivisionCurve(Layout.STAGE, Layout.STAGE);
        SubdivisionCurveView view = new SubdivisionCurveView(curve, Offscreen.FONTS);
        curve.press(100, 100);
        curve.release();
        curve.press(300, 300);
        curve.release();
        curve.key('R', 0, 0);
        curve.key('R', 0, 0);
        assertTrue(view.status().startsWith("level 5 of 8"), view.status());
        assertTrue(view.status().contains("2 points, 33 on the curve"), view.status());
        curve.press(300, 300);
        curve.drag(100, 100);
        curve.release();
        assertTrue(view.status().contains("2 points (1 on its neighbour, merged), 1 on the curve"), view.status());
    }

    @Test
    void theAnimationShowsItsSchemeTimeAndPlayback() {
        AnimationModel animation = new AnimationModel(Layout.STAGE, Layout.STAGE);
        AnimationView view = new AnimationView(animation, Offscreen.FONTS, Layout.STAGE, Layout.STAGE);
        assertTrue(view.status().startsWith("no keyframes yet"), view.status());
        for (int k = 0; k < 5; k++) {
            animation.press(100 + 80 * k, 200 + 40 * (k % 2));
            animation.release();
        }
        assertTrue(view.status().contains("global: through all 5 keyframes"), view.status());
        animation.key('g', 0, 0);
        animation.key('2', 0, 0);
        assertTrue(view.status().contains("local: the 4 keyframes around t"), view.status());
        assertTrue(view.status().contains("t = 2.00 s   paused   selected: 2"), view.status());
        animation.key(' ', 0, 0);
        assertTrue(view.status().endsWith("playing   selected: 2"), view.status());
    }

    @Test
    void theAnimationSaysWhenTheGlobalPolynomialTakesTheDiskOffTheWindow() {
        AnimationModel animation = new AnimationModel(Layout.STAGE, Layout.STAGE);
        AnimationView view = new AnimationView(animation, Offscreen.FONTS, Layout.STAGE, Layout.STAGE);
        // ten keyframes zigzagging: the polynomial through them swings far out between the last two
        for (int k = 0; k < 10; k++) {
            animation.press(30 + 60 * k, k % 2 == 0 ? 150 : 450);
            animation.release();
        }
        animation.key(' ', 0, 0);
        animation.advance(8.5);
        animation.key(' ', 0, 0);
        double y = animation.blend().poseAt(8.5).orElseThrow().y();
        assertTrue(y < 0 || y >= Layout.STAGE, "the case must leave the window: y = " + y);
        assertTrue(view.status().contains("\noff the window, "), view.status());
        animation.key('g', 0, 0);
        assertTrue(!view.status().contains("off the window"), view.status());
    }
}
