package lagrange.view.curve;

import static lagrange.view.curve.CurveSchemeFixtures.CLICKS;
import static lagrange.view.curve.CurveSchemeFixtures.curveThrough;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import lagrange.curve.Scheme;
import lagrange.curve.SubdivisionCurve;
import lagrange.sketch.Pixels;
import lagrange.view.Column;
import lagrange.view.Offscreen;
import org.junit.jupiter.api.Test;
import processing.core.PGraphics;

/** The curve mode's legend: the name of each curve shown, in its colour, below the stage or beside it. */
class CurveLegendViewTest {

    @Test
    void theLegendNamesEachCurveShownInItsColour() {
        SubdivisionCurve curve = curveThrough(CLICKS, "jgc]]");
        assertEquals(java.util.List.of("Neville subdivision, chordal t", "J-spline s = 1: cubic B-spline",
                "Catmull-Rom, centripetal t", "global polynomial, chordal t"), CurveLegend.labels(curve.settings()));
        // in the band below the stage of the square window, and in the column of a wide one
        for (int[] window : new int[][] {{600, 600}, {1280, 720}}) {
            SubdivisionCurveView view = new SubdivisionCurveView(curve, Offscreen.FONTS);
            PGraphics g = Offscreen.frame(view, window[0], window[1]);
            lagrange.window.Layout layout = Offscreen.layout(view, window[0], window[1]);
            Scheme[] order = Scheme.values();
            float inner = (float) layout.columnWidth() - 2 * Column.GAP;
            int columns = CurveLegend.columns(inner);
            assertEquals(window[0] == 600 ? 2 : 1, columns, "two entries a row below the stage, one beside it");
            double entry = inner / columns;
            for (int line = 0; line < order.length; line++) {
                int colour = SubdivisionCurveView.colour(order[line]);
                double columnY = Column.GAP + CurveLegend.LINE * (line / columns) + CurveLegend.LINE / 2.0 + 3;
                int y = (int) Math.round(layout.columnY() + layout.columnScale() * columnY);
                double cell = Column.GAP + entry * (line % columns);
                int left = (int) (layout.columnX() + layout.columnScale() * cell);
                int right = (int) (layout.columnX() + layout.columnScale() * (cell + entry));
                assertTrue(colourInRow(g, y, left, right, colour) > 20, "legend entry " + line + " in the colour of "
                        + order[line] + " in a window of " + window[0] + " x " + window[1]);
            }
        }
        curve.key('u', 0, 0);
        curve.key('g', 0, 0);
        curve.key('c', 0, 0);
        assertEquals(java.util.List.of("Neville subdivision, centripetal t", "J-spline s = 1: cubic B-spline"),
                CurveLegend.labels(curve.settings()));
        curve.key(']', 0, 0);
        assertEquals("J-spline s = 1.25", CurveLegend.label(Scheme.J_SPLINE, curve.settings()), "no name");
    }

    private static int colourInRow(PGraphics g, int y, int from, int to, int colour) {
        int count = 0;
        for (int x = from; x < to; x++) {
            for (int dy = -3; dy <= 3; dy++) {
                if (Pixels.close(Offscreen.pixel(g, x, y + dy), colour, Pixels.LOSSLESS_TOLERANCE)) {
                    count++;
                    break;
                }
            }
        }
        return count;
    }
}
