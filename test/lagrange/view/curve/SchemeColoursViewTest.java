package lagrange.view.curve;

import static lagrange.view.curve.CurveSchemeFixtures.CLICKS;
import static lagrange.view.curve.CurveSchemeFixtures.SHORT_EDGE;
import static lagrange.view.curve.CurveSchemeFixtures.curveThrough;
import static lagrange.view.curve.CurveSchemeFixtures.pointsInColour;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import lagrange.curve.Scheme;
import lagrange.curve.SubdivisionCurve;
import lagrange.sketch.Pixels;
import lagrange.view.CurveStroke;
import lagrange.view.Header;
import lagrange.view.NumberedDisk;
import lagrange.view.Offscreen;
import lagrange.window.Layout;
import org.junit.jupiter.api.Test;
import processing.core.PGraphics;

/** Offscreen renders of the curve mode's four curves: each in its colour, clipped between the bands, hidden ones not drawn. */
class SchemeColoursViewTest {

    @Test
    void eachCurveIsDrawnInItsColourWhereItsPointsAre() {
        SubdivisionCurve curve = curveThrough(CLICKS, "jgRR");
        PGraphics g = Offscreen.render(new SubdivisionCurveView(curve, Offscreen.FONTS));
        for (Scheme scheme : new Scheme[] {Scheme.LECTURE, Scheme.J_SPLINE, Scheme.GLOBAL}) {
            int[] seen = pointsInColour(g, curve, scheme, SubdivisionCurveView.colour(scheme));
            assertTrue(seen[1] > 10, scheme + ": enough points apart from the others to check: " + seen[1]);
            assertEquals(seen[1], seen[0], scheme + " in its colour");
        }
    }

    /**
     * Catmull-Rom keeps close to the lecture's chordal curve (both interpolate, both cubic-like):
     * beside the lecture's uniform curve, which loops at the short edge, there is room to see it.
     */
    @Test
    void theCatmullRomCurveIsDrawnInItsColourWhereItsPointsAre() {
        SubdivisionCurve curve = curveThrough(SHORT_EDGE, "cuuRRR");
        PGraphics g = Offscreen.render(new SubdivisionCurveView(curve, Offscreen.FONTS));
        int[] seen = pointsInColour(g, curve, Scheme.CATMULL_ROM, SubdivisionCurveView.CATMULL_ROM_COLOUR);
        assertTrue(seen[1] > 10, "enough points apart from the lecture's curve to check: " + seen[1]);
        assertEquals(seen[1], seen[0], "Catmull-Rom in its colour");
    }

    @Test
    void theCurvesAreClippedToTheDrawingAreaBetweenTheHeadersBands() {
        // six points give a global polynomial that swings up under the top band; upside down,
        // down under the bottom one
        int[][] upsideDown = java.util.Arrays.stream(CLICKS).map(c -> new int[] {c[0], 640 - c[1]}).toArray(int[][]::new);
        SubdivisionCurve up = curveThrough(CLICKS, "g");
        SubdivisionCurve down = curveThrough(upsideDown, "g");
        assertTrue(java.util.Arrays.stream(up.curves().points(Scheme.GLOBAL)).anyMatch(p -> p[1] < Header.TOP_BAND / 2),
                "the global polynomial goes under the top band");
        assertTrue(java.util.Arrays.stream(down.curves().points(Scheme.GLOBAL))
                .anyMatch(p -> p[0] > 0 && p[0] < Layout.STAGE && p[1] > Layout.STAGE - Header.BOTTOM_BAND / 2),
                "upside down, under the bottom band");
        // the clip reaches a stroke's width into each band, and the stroke half its width beyond that
        int reach = (int) (2 * CurveStroke.WEIGHT);
        PGraphics g = Offscreen.render(new SubdivisionCurveView(up, Offscreen.FONTS));
        assertEquals(0, colourInRows(g, 0, Header.TOP_BAND - reach, SubdivisionCurveView.GLOBAL_COLOUR),
                "nothing under the top band");
        int[] seen = pointsInColour(g, up, Scheme.GLOBAL, SubdivisionCurveView.GLOBAL_COLOUR);
        assertTrue(seen[0] > 10, "but drawn between the bands: " + seen[0]);
        PGraphics upsideDownDrawn = Offscreen.render(new SubdivisionCurveView(down, Offscreen.FONTS));
        assertEquals(0, colourInRows(upsideDownDrawn, Layout.STAGE - Header.BOTTOM_BAND + reach, Layout.STAGE,
                SubdivisionCurveView.GLOBAL_COLOUR), "nothing under the bottom band");
    }

    @Test
    void hiddenCurvesAreNotDrawn() {
        SubdivisionCurve shown = curveThrough(CLICKS, "jgcRR");
        SubdivisionCurve curve = curveThrough(CLICKS, "RR");
        PGraphics g = Offscreen.render(new SubdivisionCurveView(curve, Offscreen.FONTS));
        for (Scheme scheme : new Scheme[] {Scheme.J_SPLINE, Scheme.GLOBAL, Scheme.CATMULL_ROM}) {
            int[] seen = pointsInColour(g, shown, scheme, SubdivisionCurveView.colour(scheme));
            assertEquals(0, seen[0], scheme + " hidden");
        }
    }

    @Test
    void theColoursDifferEnoughToTellTheCurvesApart() {
        int[] colours = {SubdivisionCurveView.CURVE_COLOUR, SubdivisionCurveView.J_SPLINE_COLOUR,
            SubdivisionCurveView.GLOBAL_COLOUR, SubdivisionCurveView.CATMULL_ROM_COLOUR, Header.MESSAGE_COLOUR,
            NumberedDisk.SELECTED_COLOUR};
        for (int a = 0; a < 4; a++) {
            for (int b = a + 1; b < colours.length; b++) {
                assertFalse(Pixels.close(colours[a], colours[b], Pixels.TOLERANCE), a + " and " + b);
            }
        }
    }

    private static int colourInRows(PGraphics g, int fromY, int toY, int colour) {
        int count = 0;
        for (int y = fromY; y < toY; y++) {
            for (int x = 0; x < Layout.STAGE; x++) {
                if (Pixels.close(Offscreen.pixel(g, x, y), colour, Pixels.LOSSLESS_TOLERANCE)) {
                    count++;
                }
            }
        }
        return count;
    }
}
