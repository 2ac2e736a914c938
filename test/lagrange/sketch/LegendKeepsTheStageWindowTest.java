package lagrange.sketch;

import static org.junit.jupiter.api.Assertions.assertEquals;

import lagrange.window.Layout;
import org.junit.jupiter.api.Test;
import processing.data.JSONArray;
import processing.data.JSONObject;

/**
 * Issue 27, item 3, in a real window: in the squarer window a curve turned on (j, g, c) once
 * moved the stage, so that a press where a point was a moment ago added a new point. Now the
 * band keeps the legend's room: after each key a press on point 2 still takes it, and a drag
 * moves it; the snapshot's stage lies where the clicks were aimed.
 */
class LegendKeepsTheStageWindowTest {

    private static final int[][] CLICKS = {{120, 420}, {220, 240}, {360, 300}, {480, 180}};

    @Test
    void aPressOnAPointAfterJGAndCTakesThatPoint() throws Exception {
        try (RealWindow window = new RealWindow()) {
            window.key("Tab");
            Layout layout = RealWindow.curveLayout(Sketch.SIZE, Sketch.SIZE);
            for (int[] click : CLICKS) {
                window.clickOnStage(layout, click[0], click[1]);
            }
            double[] at = {CLICKS[2][0], CLICKS[2][1]};
            String keys = "jgc";
            for (int k = 0; k < keys.length(); k++) {
                window.key(String.valueOf(keys.charAt(k)));
                double[] to = {at[0] - 20, at[1] + 30};
                window.drag(windowX(layout, at[0]), windowY(layout, at[1]), windowX(layout, to[0]), windowY(layout, to[1]));
                at = to;
            }
            window.keyInPlace("p");
            JSONObject data = RealWindow.json(window.awaitPicture("P000.json"));
            JSONObject view = data.getJSONObject("view");
            assertEquals(layout.scale(), view.getDouble("scale"), 1e-12, "the stage where the clicks were aimed");
            assertEquals(layout.stageY(), view.getDouble("y"), 1e-9);
            JSONArray points = data.getJSONArray("points");
            assertEquals(CLICKS.length, points.size(), "each press took point 2: none added");
            double pixels = 3 / layout.scale(); // each drag's ends on whole pixels, three times
            assertEquals(at[0], points.getJSONObject(2).getDouble("x"), pixels, "point 2 dragged three times");
            assertEquals(at[1], points.getJSONObject(2).getDouble("y"), pixels);
        }
    }

    private static int windowX(Layout layout, double x) {
        return (int) Math.round(layout.stageX() + layout.scale() * x);
    }

    private static int windowY(Layout layout, double y) {
        return (int) Math.round(layout.stageY() + layout.scale() * y);
    }
}
