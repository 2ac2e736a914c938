package lagrange.view;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.File;
import java.util.List;
import lagrange.Neville;
import lagrange.animation.AnimationModel;
import lagrange.curve.SubdivisionCurve;
import lagrange.plot.FunctionPlot;
import lagrange.sketch.Pixels;
import lagrange.view.animation.AnimationView;
import lagrange.view.curve.SubdivisionCurveView;
import lagrange.view.plot.FunctionPlotView;
import lagrange.view.plot.PyramidCurves;
import lagrange.window.Layout;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import processing.core.PGraphics;

/**
 * Whole frames, as the window draws them, in the square default window and in a wide one: the
 * panels lie in the column, beside or below the stage, and cover nothing the stage shows.
 */
class StageLayoutViewTest {

    private static final String SIZES = "600, 600\n1280, 720\n1920, 1080";

    private static List<View> views() {
        var points = Header.freeArea(Layout.STAGE, Layout.STAGE, NumberedDisk.DIAMETER / 2);
        return List.of(new FunctionPlotView(new FunctionPlot(Layout.STAGE, points), Offscreen.FONTS),
                new SubdivisionCurveView(new SubdivisionCurve(points), Offscreen.FONTS),
                new AnimationView(AnimationView.model(Layout.STAGE, Layout.STAGE), Offscreen.FONTS, Layout.STAGE,
                        Layout.STAGE));
    }

    private static int[] inPicture(Layout layout, double x, double y) {
        return new int[] {(int) Math.round(layout.stageX() + layout.scale() * x),
            (int) Math.round(layout.stageY() + layout.scale() * y)};
    }

    /** The column lies wholly beside or below the stage. */
    private static void columnOffTheStage(Layout layout) {
        double stageRight = layout.stageX() + Layout.STAGE * layout.scale();
        double stageBottom = layout.stageY() + Layout.STAGE * layout.scale();
        assertTrue(layout.hasColumn(), "a column for the panels");
        assertTrue(layout.wide() ? layout.columnX() >= stageRight - 1e-9 : layout.columnY() >= stageBottom - 1e-9,
                "the column off the stage: " + layout);
    }

    @ParameterizedTest
    @CsvSource(textBlock = SIZES)
    void practiceFourWithThePyramidShowsTheAnswersDotAtTStar(int width, int height) {
        List<View> views = views();
        Opener opener = new Opener(new File("data/examples"), new File("target/no-pictures"), views);
        Opener.Opened opened = opener.open(new File("data/examples/5-practice-4-cubic-subdivision.json"));
        assertEquals(0, opened.view(), opened.message());
        FunctionPlotView view = (FunctionPlotView) views.get(0);
        FunctionPlot plot = (FunctionPlot) view.mode();
        assertEquals(300, plot.pyramid().probe());
        double[] ts = new double[plot.n()];
        double[] ys = new double[plot.n()];
        for (int i = 0; i < plot.n(); i++) {
            ts[i] = plot.t(i);
            ys[i] = plot.y(i);
        }
        PGraphics g = Offscreen.frame(view, width, height);
        Layout layout = Offscreen.layout(view, width, height);
        columnOffTheStage(layout);
        int[] dot = inPicture(layout, 300, Neville.iterative(ts, ys, 300));
        int colour = FunctionPlotView.colour(plot.method());
        int reach = (int) (layout.scale() * (PyramidCurves.APEX_DOT / 2 - 2));
        for (int[] d : new int[][] {{0, 0}, {-reach, 0}, {reach, 0}, {0, -reach}, {0, reach}}) {
            assertTrue(Pixels.close(Offscreen.pixel(g, dot[0] + d[0], dot[1] + d[1]), colour, Pixels.LOSSLESS_TOLERANCE),
                    "the apex's dot P(t*) at " + (dot[0] + d[0]) + ", " + (dot[1] + d[1]));
        }
    }

    @ParameterizedTest
    @CsvSource(textBlock = SIZES)
    void theLecturesPointsWithThePyramidKeepEveryDiskWhole(int width, int height) {
        FunctionPlotView view = (FunctionPlotView) views().get(0);
        FunctionPlot plot = (FunctionPlot) view.mode();
        plot.key('v', 0, 0);
        plot.hover(300, 300);
        PGraphics g = Offscreen.frame(view, width, height);
        Layout layout = Offscreen.layout(view, width, height);
        columnOffTheStage(layout);
        for (int i = 0; i < plot.n(); i++) {
            diskWhole(g, layout, plot.t(i), plot.y(i), "point " + i);
        }
    }

    /** The disk's dark ring is there all round, where it lies on the stage: nothing lies over it. */
    private static void diskWhole(PGraphics g, Layout layout, double x, double y, String what) {
        for (int k = 0; k < 16; k++) {
            double angle = 2 * Math.PI * k / 16;
            double ringX = x + NumberedDisk.DIAMETER / 2 * Math.cos(angle);
            double ringY = y + NumberedDisk.DIAMETER / 2 * Math.sin(angle);
            if (ringX > 1 && ringX < Layout.STAGE - 1) {
                int[] at = inPicture(layout, ringX, ringY);
                assertTrue(dark(g, at[0], at[1]), what + "'s ring at " + k + "/16 of a turn");
            }
        }
    }

    /** A pixel within one of (x, y) darker than mid-grey, as an antialiased black stroke is. */
    private static boolean dark(PGraphics g, int x, int y) {
        for (int dx = -1; dx <= 1; dx++) {
            for (int dy = -1; dy <= 1; dy++) {
                int rgb = Offscreen.pixel(g, x + dx, y + dy);
                if ((rgb >> 16 & 0xFF) + (rgb >> 8 & 0xFF) + (rgb & 0xFF) < 3 * 128) {
                    return true;
                }
            }
        }
        return false;
    }

    @ParameterizedTest
    @CsvSource(textBlock = SIZES)
    void theLegendOfThreeCurvesAtFortyPointsCoversNoPoint(int width, int height) {
        SubdivisionCurveView view = (SubdivisionCurveView) views().get(1);
        SubdivisionCurve curve = (SubdivisionCurve) view.mode();
        for (int i = 0; i < 40; i++) {
            // a zigzag over the whole drawing area, up to its top right corner, where a legend used to be
            curve.press(30 + 13.5 * i, i % 2 == 0 ? 135 : 505);
            curve.release();
        }
        curve.key('j', 0, 0);
        curve.key('g', 0, 0);
        PGraphics g = Offscreen.frame(view, width, height);
        Layout layout = Offscreen.layout(view, width, height);
        columnOffTheStage(layout);
        for (int i = 0; i < curve.size(); i++) {
            diskWhole(g, layout, curve.x(i), curve.y(i), "point " + i);
        }
    }

    /**
     * A keyframe at the top edge of its area, grown to the largest radius: its disk reaches into
     * the header's band, where it used to tint the title's line; it is clipped at the drawing area.
     */
    @ParameterizedTest
    @CsvSource(textBlock = SIZES)
    void theAnimationsDiskAtTheEdgeIsClippedToTheDrawingArea(int width, int height) {
        AnimationView view = (AnimationView) views().get(2);
        AnimationModel animation = (AnimationModel) view.mode();
        animation.press(200, 300);
        animation.release();
        animation.press(300, 125); // just above the keyframes. area: kept at its top edge
        animation.release();
        for (int i = 0; i < 20; i++) {
            animation.key('+', 0, 0);
        }
        var high = animation.keyframes().get(1);
        assertTrue(high.y() - high.radius() < Header.TOP_BAND - 20, "the disk reaches into the header: " + high);
        PGraphics g = Offscreen.frame(view, width, height);
        Layout layout = Offscreen.layout(view, width, height);
        int to = inPicture(layout, 0, Header.TOP_BAND)[1] - 1;
        int left = inPicture(layout, 0, 0)[0];
        int right = inPicture(layout, Header.pictureLeft(Layout.STAGE) - 2, 0)[0];
        for (int y = inPicture(layout, 0, 0)[1]; y < to; y++) {
            for (int x = left; x < right; x++) {
                int rgb = Offscreen.pixel(g, x, y);
                int r = rgb >> 16 & 0xFF;
                int gr = rgb >> 8 & 0xFF;
                int b = rgb & 0xFF;
                assertTrue(Math.max(r, Math.max(gr, b)) - Math.min(r, Math.min(gr, b)) < 6,
                        "no disk's colour under the header, at " + x + ", " + y);
            }
        }
    }

    /**
     * While a point is held the curve as it was at the press is a layer drawn once and copied
     * each frame: in any window it lies where the curve lies, the part far from the held point
     * faded in place.
     */
    @ParameterizedTest
    @CsvSource(textBlock = SIZES)
    void thePressTimeCurveLiesWhereTheCurveIsInAnyWindow(int width, int height) {
        SubdivisionCurveView view = (SubdivisionCurveView) views().get(1);
        SubdivisionCurve curve = (SubdivisionCurve) view.mode();
        int[][] clicks = {{80, 470}, {150, 220}, {260, 330}, {360, 150}, {470, 300}, {540, 480}, {560, 250}};
        for (int[] c : clicks) {
            curve.press(c[0], c[1]);
            curve.release();
        }
        curve.key('j', 0, 0); // two curves: a legend, so a band in the square window too
        curve.press(540, 480);
        curve.drag(545, 470);
        PGraphics g = Offscreen.frame(view, width, height);
        Layout layout = Offscreen.layout(view, width, height);
        int faded = CurveStroke.faded(SubdivisionCurveView.CURVE_COLOUR);
        double[][] points = curve.curves().points(lagrange.curve.Scheme.LECTURE);
        int checked = 0;
        for (int k = 0; k < points.length / 3; k++) { // the first edges: far from point 5, unmoved
            final double[] p = points[k];
            if (java.util.Arrays.stream(clicks).anyMatch(c -> Math.hypot(c[0] - p[0], c[1] - p[1]) < 15)) {
                continue; // under a disk
            }
            int[] at = inPicture(layout, points[k][0], points[k][1]);
            assertTrue(Pixels.near((x, y) -> Offscreen.pixel(g, x, y), g.width, g.height, at[0], at[1], 2, faded,
                    Pixels.TOLERANCE), "the faded curve at sample " + k + " in a window of " + width + " x " + height);
            checked++;
        }
        assertTrue(checked > 5);
    }
}
