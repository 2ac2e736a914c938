package lagrange.view.curve;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.File;
import java.nio.file.Path;
import java.util.List;
import lagrange.Subdivision.Parametrization;
import lagrange.TValues;
import lagrange.curve.SubdivisionCurve;
import lagrange.draw.Canvas;
import lagrange.plot.ShortNumbers;
import lagrange.view.DrawnScene;
import lagrange.view.Frame;
import lagrange.view.Key;
import lagrange.view.Offscreen;
import lagrange.view.Session;
import lagrange.window.Arguments;
import lagrange.window.Layout;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import processing.awt.PGraphicsJava2D;

/**
 * The curve mode's column: below the stage the legend keeps the room of every curve, so that
 * j, g and c never move the stage under the pointer (issue 27, item 3); beside it the legend and
 * the points' t-values explain the curve (item 4).
 */
class CurvePanelsTest {

    private static final double[][] CLICKS = {{120, 420}, {220, 240}, {360, 300}, {480, 180}};

    @TempDir
    Path pictures;

    @Test
    void aCurveTurnedOnOrOffNeverMovesTheStageSoAPressOnAPointStillTakesIt() {
        for (int[] window : new int[][] {{600, 600}, {600, 760}, {700, 600}}) {
            Session session = new Session(new File("data"), pictures.toFile(), Arguments.LECTURE_LESSON, "wo");
            session.key(Key.typed(Key.TAB));
            Layout before = frame(session, window);
            for (double[] click : CLICKS) {
                session.press(windowX(before, click[0]), windowY(before, click[1]));
                session.release();
                assertEquals(before, frame(session, window), "a point added: the stage stays");
            }
            for (char key : "jgcjgcj".toCharArray()) {
                session.key(Key.typed(key));
                Layout after = frame(session, window);
                String where = window[0] + " x " + window[1] + " after " + key;
                assertEquals(before, after, where + ": the stage where it was");
                // a press where point 2 was a frame ago takes point 2, and adds none
                session.press(windowX(after, CLICKS[2][0]), windowY(after, CLICKS[2][1]));
                session.release();
                assertEquals(CLICKS.length, ((List<?>) session.snapshot().get("points")).size(), where);
            }
        }
    }

    @Test
    void belowTheStageTheLegendIsAsHighWithOneCurveAsWithAll() {
        SubdivisionCurve curve = curve();
        Canvas g = new DrawnScene(600, 600);
        CurveLegend one = new CurveLegend(curve.settings(), SubdivisionCurveView::colour, Offscreen.FONTS.text, true);
        float lower = one.height(g, 584);
        for (char key : "jgc".toCharArray()) {
            curve.key(key, 0, 0);
        }
        CurveLegend all = new CurveLegend(curve.settings(), SubdivisionCurveView::colour, Offscreen.FONTS.text, true);
        assertEquals(lower, all.height(g, 584), "room kept for all four");
        assertEquals(2 * CurveLegend.LINE + 6, lower, 0, "two entries a row: two rows");
        CurveLegend beside = new CurveLegend(curve.settings(), SubdivisionCurveView::colour, Offscreen.FONTS.text, false);
        assertEquals(4 * CurveLegend.LINE + 6, beside.height(g, 450), 0, "beside the stage, one a line, as many as shown");
    }

    @Test
    void besideTheStageTheTValuesOfThePointsAreShownAsTheSchemeComputesThem() {
        SubdivisionCurve curve = curve();
        SubdivisionCurveView view = new SubdivisionCurveView(curve, Offscreen.FONTS);
        for (Parametrization parametrization : new Parametrization[] {Parametrization.CHORDAL, Parametrization.CENTRIPETAL}) {
            DrawnScene drawn = DrawnScene.of(new Frame.Content(view, 1, 4, "", List.of(), ""), 1280, 720);
            double[] t = TValues.of(CLICKS, parametrization);
            assertEquals(0, t[0]);
            for (int i = 0; i < t.length; i++) {
                String entry = "t" + i + " = " + ShortNumbers.decimal(t[i]);
                assertEquals(1, drawn.textsWith(entry).size(), parametrization + ": " + entry);
            }
            assertEquals(1, drawn.textsWith(TValuesPanel.title(parametrization)).size(), "the title, whole");
            curve.key('u', 0, 0); // chordal, then centripetal
        }
        assertTrue(TValuesPanel.title(Parametrization.CHORDAL).endsWith("each edge adds its length"));
    }

    private static SubdivisionCurve curve() {
        SubdivisionCurve curve = new SubdivisionCurve(Layout.STAGE, Layout.STAGE);
        for (double[] c : CLICKS) {
            curve.press(c[0], c[1]);
            curve.release();
        }
        return curve;
    }

    private static Layout frame(Session session, int[] window) {
        PGraphicsJava2D g = Offscreen.canvas();
        g.setSize(window[0], window[1]);
        g.beginDraw();
        session.draw(Offscreen.on(g), 0);
        g.endDraw();
        return session.layout();
    }

    private static double windowX(Layout layout, double stageX) {
        return layout.stageX() + layout.scale() * stageX;
    }

    private static double windowY(Layout layout, double stageY) {
        return layout.stageY() + layout.scale() * stageY;
    }
}
