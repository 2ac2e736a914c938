package lagrange.view.animation;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import lagrange.Neville;
import lagrange.animation.AnimationModel;
import lagrange.animation.Keyframe;
import lagrange.sketch.Pixels;
import lagrange.sketch.Sketch;
import lagrange.view.Offscreen;
import lagrange.window.Layout;
import org.junit.jupiter.api.Test;
import processing.core.PGraphics;
import processing.data.JSONObject;

class AnimationViewTest {

    private static final int[][] CLICKS = {{100, 400}, {250, 200}, {400, 380}, {520, 220}};

    /** Four keyframes at 0, 1, 2, 3 s, played to 1.5 s and paused there. */
    private static AnimationModel playedToOneAndAHalfSeconds() {
        AnimationModel animation = new AnimationModel(Layout.STAGE, Layout.STAGE);
        for (int[] c : CLICKS) {
            animation.press(c[0], c[1]);
            animation.release();
        }
        animation.key('0', 0, 0);
        animation.key(' ', 0, 0);
        animation.advance(1.5);
        animation.key(' ', 0, 0);
        return animation;
    }

    @Test
    void theAnimatedDiskStandsWhereNevilleBlendsTheKeyframesAtTheCurrentTime() {
        AnimationModel animation = playedToOneAndAHalfSeconds();
        assertEquals(1.5, animation.time(), 1e-12);
        List<Keyframe> keys = animation.keyframes();
        double[] times = keys.stream().mapToDouble(Keyframe::time).toArray();
        double x = Neville.iterative(times, keys.stream().mapToDouble(Keyframe::x).toArray(), 1.5);
        double y = Neville.iterative(times, keys.stream().mapToDouble(Keyframe::y).toArray(), 1.5);
        double red = Neville.iterative(times, keys.stream().mapToDouble(Keyframe::red).toArray(), 1.5);
        double green = Neville.iterative(times, keys.stream().mapToDouble(Keyframe::green).toArray(), 1.5);
        double blue = Neville.iterative(times, keys.stream().mapToDouble(Keyframe::blue).toArray(), 1.5);
        int colour = 0xFF000000 | channel(red) << 16 | channel(green) << 8 | channel(blue);

        PGraphics g = Offscreen.render(new AnimationView(animation, Offscreen.FONTS, Layout.STAGE, Layout.STAGE));
        double angle = animation.pose().orElseThrow().angle();
        // a point inside the disk, across from its orientation mark
        int px = (int) Math.round(x - 8 * Math.cos(angle));
        int py = (int) Math.round(y - 8 * Math.sin(angle));
        assertTrue(Pixels.close(Offscreen.pixel(g, px, py), colour, 12),
                "the animated disk's colour at its blended place: " + Integer.toHexString(Offscreen.pixel(g, px, py))
                        + " expected " + Integer.toHexString(colour));
        // the orientation mark: a dark line from the centre along the blended angle
        int mx = (int) Math.round(x + 8 * Math.cos(angle));
        int my = (int) Math.round(y + 8 * Math.sin(angle));
        assertTrue(Offscreen.near(g, mx, my, 1, 0xFF000000), "the orientation mark");
        assertTrue(!Offscreen.near(g, px, py, 1, 0xFF000000), "no mark across from it");
    }

    private static int channel(double value) {
        return (int) Math.round(Math.max(0, Math.min(255, value)));
    }

    @Test
    void theTimelineMarksEachKeyframeAndTheCurrentTime() {
        AnimationModel animation = playedToOneAndAHalfSeconds();
        PGraphics g = Offscreen.render(new AnimationView(animation, Offscreen.FONTS, Layout.STAGE, Layout.STAGE));
        int y = g.height - AnimationView.TIMELINE_FROM_BOTTOM;
        for (Keyframe k : animation.keyframes()) {
            int x = (int) Math.round(animation.timeline().x(k.time(), 0, 3));
            assertTrue(Offscreen.near(g, x, y + 4, 1, 0xFF000000) || Offscreen.near(g, x, y + 4, 1,
                    AnimationView.SELECTED_COLOUR), "tick at " + k.time() + " s");
        }
        int now = (int) Math.round(animation.timeline().x(1.5, 0, 3));
        assertTrue(Offscreen.near(g, now, y + 8, 1, AnimationView.NOW_COLOUR), "the current time");
    }

    @Test
    void theFaintPathIsDrawnThroughTheKeyframesBlends() {
        AnimationModel animation = playedToOneAndAHalfSeconds();
        PGraphics g = Offscreen.render(new AnimationView(animation, Offscreen.FONTS, Layout.STAGE, Layout.STAGE));
        List<Keyframe> keys = animation.keyframes();
        double[] times = keys.stream().mapToDouble(Keyframe::time).toArray();
        double[] xs = keys.stream().mapToDouble(Keyframe::x).toArray();
        double[] ys = keys.stream().mapToDouble(Keyframe::y).toArray();
        // between keyframes 2 and 3, away from both disks and the animated one
        double t = 2.5;
        int x = (int) Math.round(Neville.iterative(times, xs, t));
        int y = (int) Math.round(Neville.iterative(times, ys, t));
        assertTrue(Offscreen.near(g, x, y, 1, AnimationView.PATH_COLOUR), "path at " + t + " s");
        assertTrue(!Offscreen.near(g, x, y - 12, 0, AnimationView.PATH_COLOUR), "and only there");
    }

    @Test
    void theSnapshotHoldsTheKeyframes() {
        AnimationModel animation = playedToOneAndAHalfSeconds();
        JSONObject json = JSONObject.parse(new AnimationView(animation, Offscreen.FONTS, Layout.STAGE, Layout.STAGE).snapshot().toString());
        assertEquals("animation", json.getString("mode"));
        assertEquals("global", json.getString("scheme"));
        assertEquals(1.5, json.getDouble("time"), 1e-12);
        assertEquals(4, json.getJSONArray("keyframes").size());
        JSONObject third = json.getJSONArray("keyframes").getJSONObject(2);
        assertEquals(2, third.getDouble("time"));
        assertEquals(400, third.getDouble("x"));
        assertEquals(380, third.getDouble("y"));
    }
}
