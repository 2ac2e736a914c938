package lagrange.web;

import java.util.List;
import lagrange.Subdivision;
import lagrange.animation.AnimationModel;
import lagrange.animation.KeyframeTrack;
import lagrange.bench.SubdivisionBenchmark;
import lagrange.curve.SubdivisionCurve;
import lagrange.files.StateLink;
import lagrange.plot.FunctionPlot;
import lagrange.view.Fonts;
import lagrange.view.View;
import lagrange.view.animation.AnimationView;
import lagrange.view.curve.SubdivisionCurveView;
import lagrange.view.plot.FunctionPlotView;
import lagrange.window.Layout;

/**
 * The desktop's benchmark frames (lagrange.view.FrameBenchmark) as links, so that the page is
 * timed on the very states the window is: Part A at 10 constraints, recursive; its pyramid at
 * level 2; 30 zigzag points refined 8 times; 10 keyframes, global, playing. Each with the point
 * FrameBenchmark drags.
 */
final class BenchmarkScenes {

    private BenchmarkScenes() {
    }

    static List<WebBenchmark.Scene> desktops() {
        Fonts fonts = new Fonts();
        FunctionPlot plot = tenConstraints();
        FunctionPlot pyramid = tenConstraints();
        pyramid.key('v', 0, 0);
        pyramid.hover(300, 300);
        pyramid.key('t', 0, 0); // held at 300, as a link opens it
        pyramid.arrow(lagrange.mode.Mode.Arrow.UP);
        SubdivisionCurve curve = new SubdivisionCurve(Layout.STAGE, Layout.STAGE);
        for (double[] p : SubdivisionBenchmark.zigzag(30)) {
            curve.press(p[0], p[1]);
            curve.release();
        }
        while (curve.levels() < Subdivision.MAX_LEVELS) {
            curve.key('R', 0, 0);
        }
        AnimationModel animation = new AnimationModel(Layout.STAGE, Layout.STAGE);
        for (int i = 0; i < KeyframeTrack.MAX_KEYFRAMES; i++) {
            animation.press(50 + 55 * i, i % 2 == 0 ? 200 : 420);
            animation.release();
        }
        animation.key(' ', 0, 0);
        return List.of(
                scene("function plot, 10 constraints, recursive (FrameBenchmark's)", new FunctionPlotView(plot, fonts), plot.t(4), plot.y(4)),
                scene("pyramid, 10 constraints, level 2 (FrameBenchmark's)", new FunctionPlotView(pyramid, fonts), pyramid.t(4), pyramid.y(4)),
                scene("curve, 30 points, 8 levels (FrameBenchmark's)", new SubdivisionCurveView(curve, fonts), curve.x(15), curve.y(15)),
                scene("animation, 10 keyframes, global, playing (FrameBenchmark's)",
                        new AnimationView(animation, fonts, Layout.STAGE, Layout.STAGE),
                        animation.keyframes().get(5).x(), animation.keyframes().get(5).y()));
    }

    private static FunctionPlot tenConstraints() {
        FunctionPlot plot = new FunctionPlot(Layout.STAGE, Layout.STAGE);
        for (int t = 50; plot.count() < FunctionPlot.MAX_CONSTRAINTS; t += 100) {
            plot.key('.', t, 250);
        }
        return plot;
    }

    private static WebBenchmark.Scene scene(String name, View view, double x, double y) {
        return new WebBenchmark.Scene(name, "#" + StateLink.encode(view.snapshot().toString()), x, y);
    }
}
