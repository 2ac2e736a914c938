package lagrange.view;

import java.util.concurrent.TimeUnit;
import lagrange.Neville.Method;
import lagrange.Subdivision;
import lagrange.animation.AnimationModel;
import lagrange.animation.KeyframeBlend;
import lagrange.animation.KeyframeTrack;
import lagrange.bench.SubdivisionBenchmark;
import lagrange.draw.Canvas;
import lagrange.draw.Picture;
import lagrange.curve.SubdivisionCurve;
import lagrange.plot.FunctionPlot;
import lagrange.view.animation.AnimationView;
import lagrange.view.curve.SubdivisionCurveView;
import lagrange.view.plot.FunctionPlotView;
import lagrange.web.ReferenceScene;
import lagrange.window.Layout;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.Warmup;
import processing.awt.PGraphicsJava2D;
import processing.core.PApplet;

/**
 * One frame of each mode at its heaviest allowed settings, drawn as Sketch.draw() draws it
 * (the mode advances by a 60th of a second; the {@link Frame}: the stage with the mode's view and
 * the header, the column with its panels) into an offscreen Java2D canvas of the window's size
 * with the window's smooth(4), a drag before each frame so that the curve is computed again; and
 * the reference frame every mode's is given as a ratio to, which makes figures of machines of
 * different speeds comparable: the lecture's own Part A as its code draws it ({@link ReferenceScene}),
 * scaled into the window, a point dragged.
 */
@State(Scope.Thread)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MICROSECONDS)
@Fork(value = 1, jvmArgsAppend = "-Djava.awt.headless=true")
// Java2D's drawing code takes longer to compile than the models': with 3 warm-up seconds the
// frames still got faster through the measured ones, so this class warms up for 10.
@Warmup(iterations = 10, time = 1)
@Measurement(iterations = 5, time = 1)
public class FrameBenchmark {

    /** The modes of Sketch, in its order. */
    private static final int MODES = 3;

    /** The window: the default square, and a full-HD screen in the wide layout (the column beside the stage). */
    @Param({"600x600", "1920x1080"})
    public String window;

    private PGraphicsJava2D g;
    private Header header;
    private Frame frameDrawer;
    /** Per view, its layout: kept while a point is held, as the sketch keeps it. */
    private final java.util.Map<View, lagrange.window.Layout> layouts = new java.util.HashMap<>();
    private FunctionPlotView plotView;
    private FunctionPlotView pyramidView;
    private double[] pyramidPress;
    private SubdivisionCurveView curveView;
    private AnimationView animationView;
    /**
     * Where the mouse pressed in each mode; dragging, it goes one and two pixels down in turn:
     * every frame moves the point, and never back to where it was pressed, where the curve mode
     * would find nothing moved since the press and stroke nothing over its press-time layer.
     */
    private double[] plotPress;
    private double[] curvePress;
    private double[] animationPress;
    private double dragStep;

    @Setup
    public void modes() {
        PApplet applet = Offscreen.APPLET;
        Fonts fonts = new Fonts();
        header = new Header(new java.io.File("data"), fonts);
        g = new PGraphicsJava2D();
        g.setParent(applet);
        g.setPrimary(false);
        g.smooth(4);
        String[] sides = window.split("x");
        g.setSize(Integer.parseInt(sides[0]), Integer.parseInt(sides[1]));
        frameDrawer = new Frame(header, fonts);

        // Part A: the lecture's 5 constraints, 5 more added with '.', recursive (the default).
        FunctionPlot plot = new FunctionPlot(Layout.STAGE, Layout.STAGE);
        for (int t = 50; plot.count() < FunctionPlot.MAX_CONSTRAINTS; t += 100) {
            plot.key('.', t, 250);
        }
        if (plot.n() != FunctionPlot.MAX_CONSTRAINTS || plot.method() != Method.RECURSIVE) {
            throw new IllegalStateException("Part A is not at 10 constraints, recursive");
        }
        plotPress = new double[] {plot.t(4), plot.y(4)};
        plot.press(plotPress[0], plotPress[1]);
        plotView = new FunctionPlotView(plot, fonts);
        pyramidView = pyramidPlot(fonts);

        // Part B: 30 clicked points, refined MAX_LEVELS times.
        SubdivisionCurve curve = refinedCurve();
        if (curve.refined().length != (30 - 1) * (1 << Subdivision.MAX_LEVELS) + 1) {
            throw new IllegalStateException("Part B is not at 30 points, MAX_LEVELS");
        }
        curvePress = new double[] {curve.x(15), curve.y(15)};
        curve.press(curvePress[0], curvePress[1]);
        curveView = new SubdivisionCurveView(curve, fonts);

        // Animation: 10 keyframes (the most), the global blend (a polynomial through all of
        // them), playing, while keyframe 5 is dragged.
        AnimationModel animation = new AnimationModel(Layout.STAGE, Layout.STAGE);
        for (int i = 0; i < KeyframeTrack.MAX_KEYFRAMES; i++) {
            animation.press(50 + 55 * i, i % 2 == 0 ? 200 : 420);
            animation.release();
        }
        animation.key(' ', 0, 0);
        if (animation.keyframes().size() != KeyframeTrack.MAX_KEYFRAMES
                || animation.scheme() != KeyframeBlend.Scheme.GLOBAL || !animation.isPlaying()) {
            throw new IllegalStateException("the animation is not at 10 keyframes, global, playing");
        }
        animationPress = new double[] {animation.keyframes().get(5).x(), animation.keyframes().get(5).y()};
        animation.press(animationPress[0], animationPress[1]);
        animationView = new AnimationView(animation, fonts, Layout.STAGE, Layout.STAGE);
    }

    /**
     * Part A as above with Neville's pyramid shown at level 2, the level that draws the most
     * curves (8 runs over the 9 below), the probe between points, point 4 dragged.
     */
    private FunctionPlotView pyramidPlot(Fonts fonts) {
        FunctionPlot plot = new FunctionPlot(Layout.STAGE, Layout.STAGE);
        for (int t = 50; plot.count() < FunctionPlot.MAX_CONSTRAINTS; t += 100) {
            plot.key('.', t, 250);
        }
        plot.key('v', 0, 0);
        plot.hover(300, 300);
        plot.arrow(lagrange.mode.Mode.Arrow.UP);
        if (plot.n() != FunctionPlot.MAX_CONSTRAINTS || plot.pyramid().level() != 2 || !plot.pyramid().isShown()) {
            throw new IllegalStateException("Part A's pyramid is not shown at 10 constraints, level 2");
        }
        pyramidPress = new double[] {plot.t(4), plot.y(4)};
        plot.press(pyramidPress[0], pyramidPress[1]);
        return new FunctionPlotView(plot, fonts);
    }

    /** 30 clicked points (SubdivisionBenchmark's zigzag), refined MAX_LEVELS times. */
    private static SubdivisionCurve refinedCurve() {
        SubdivisionCurve curve = new SubdivisionCurve(Layout.STAGE, Layout.STAGE);
        for (double[] p : SubdivisionBenchmark.zigzag(30)) {
            curve.press(p[0], p[1]);
            curve.release();
        }
        while (curve.levels() < Subdivision.MAX_LEVELS) {
            curve.key('R', 0, 0);
        }
        return curve;
    }

    private PGraphicsJava2D frame(View view, double[] press, int index) {
        dragStep = 1 - dragStep;
        view.mode().drag(press[0], press[1] + 1 + dragStep);
        view.mode().advance(1.0 / 60);
        g.beginDraw();
        Frame.Content content = new Frame.Content(view, index, MODES, "", java.util.List.of());
        frameDrawer.draw(Offscreen.on(g), layouts.computeIfAbsent(view, v -> frameDrawer.layout(Offscreen.on(g), content)), content);
        g.endDraw();
        return g;
    }

    private final ReferenceScene reference = new ReferenceScene();
    private Picture face;
    private double referencePressY;

    @Setup
    public void reference() throws java.io.IOException {
        face = Picture.of(java.nio.file.Files.readAllBytes(java.nio.file.Path.of("data", "pic.jpg")));
        referencePressY = reference.y(2);
        reference.press(reference.t(2), referencePressY);
    }

    /** The reference frame: the lecture's Part A on the 600 x 600 stage scaled into the window and centred, point 2 dragged. */
    @Benchmark
    public PGraphicsJava2D referenceFrame() {
        dragStep = 1 - dragStep;
        reference.drag(reference.t(2), referencePressY + 1 + dragStep);
        Canvas canvas = Offscreen.on(g);
        float scale = Math.min(g.width, g.height) / (float) ReferenceScene.SIZE;
        g.beginDraw();
        canvas.background(255);
        canvas.pushMatrix();
        canvas.translate((g.width - scale * ReferenceScene.SIZE) / 2, (g.height - scale * ReferenceScene.SIZE) / 2);
        canvas.scale(scale);
        reference.draw(canvas, face);
        canvas.popMatrix();
        g.endDraw();
        return g;
    }

    @Benchmark
    public PGraphicsJava2D functionPlot() {
        return frame(plotView, plotPress, 0);
    }

    @Benchmark
    public PGraphicsJava2D functionPlotWithPyramid() {
        return frame(pyramidView, pyramidPress, 0);
    }

    @Benchmark
    public PGraphicsJava2D subdivisionCurve() {
        return frame(curveView, curvePress, 1);
    }

    @Benchmark
    public PGraphicsJava2D animation() {
        return frame(animationView, animationPress, 2);
    }

    /** Part B with all three curves: the lecture's, the J-spline and the global polynomial. */
    private SubdivisionCurveView schemesView;
    private double[] schemesPress;

    /**
     * Part B as above (30 zigzag points, MAX_LEVELS) with the J-spline ('j') and the global
     * polynomial ('g') on: a drag before each frame computes all three again.
     */
    @Setup
    public void curveSchemes() {
        SubdivisionCurve curve = refinedCurve();
        curve.key('j', 0, 0);
        curve.key('g', 0, 0);
        if (!curve.settings().shows(lagrange.curve.Scheme.J_SPLINE)
                || !curve.settings().shows(lagrange.curve.Scheme.GLOBAL)) {
            throw new IllegalStateException("Part B does not show all three curves");
        }
        schemesPress = new double[] {curve.x(15), curve.y(15)};
        curve.press(schemesPress[0], schemesPress[1]);
        schemesView = new SubdivisionCurveView(curve, new Fonts());
    }

    @Benchmark
    public PGraphicsJava2D subdivisionCurveAllSchemes() {
        return frame(schemesView, schemesPress, 1);
    }
}
