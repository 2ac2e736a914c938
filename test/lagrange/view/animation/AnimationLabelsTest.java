package lagrange.view.animation;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import lagrange.animation.AnimationModel;
import lagrange.animation.Keyframe;
import lagrange.sketch.Pixels;
import lagrange.sketch.Sketch;
import lagrange.view.Offscreen;
import lagrange.window.Layout;
import org.junit.jupiter.api.Test;
import processing.core.PGraphics;
import processing.data.JSONObject;

/** The animation's numbers and marks readable on any fill, its timeline's numbers apart, its JSON in the window's units. */
class AnimationLabelsTest {

    private static PGraphics render(AnimationModel animation) {
        return Offscreen.render(new AnimationView(animation, Offscreen.FONTS, Layout.STAGE, Layout.STAGE));
    }

    /** Keyframes 0..3 along y = 250; keyframe 3 (the palette's blue) selected, so the solid disk stands on it. */
    private static AnimationModel fourInARow() {
        AnimationModel animation = new AnimationModel(Layout.STAGE, Layout.STAGE);
        for (int k = 0; k < 4; k++) {
            animation.press(100 + 120 * k, 250);
            animation.release();
        }
        return animation;
    }

    @Test
    void aNumberOnTheDarkSolidDiskStandsOnAWhiteHalo() {
        AnimationModel animation = fourInARow();
        Keyframe three = animation.keyframes().get(3);
        assertEquals(three, animation.pose().orElseThrow(), "the solid disk is keyframe 3's");
        PGraphics g = render(animation);
        int x = (int) three.x();
        int y = (int) three.y();
        assertTrue(Offscreen.near(g, x, y, 6, 0xFF000000), "the black number");
        assertTrue(Offscreen.near(g, x, y, 6, 0xFFFFFFFF), "its white halo, on a disk with no white of its own");
    }

    @Test
    void theOrientationMarkLeavesTheNumberClear() {
        AnimationModel animation = fourInARow();
        Keyframe zero = animation.keyframes().get(0);
        assertEquals(0, zero.angle(), "keyframe 0 points right");
        PGraphics g = render(animation);
        int x = (int) zero.x();
        int y = (int) zero.y();
        for (int dx = 6; dx < AnimationView.NUMBER_CLEARANCE - 1; dx++) {
            assertFalse(Pixels.close(Offscreen.pixel(g, x + dx, y), 0xFF000000, 60), "no mark at +" + dx);
        }
        assertTrue(Offscreen.near(g, x + (int) AnimationView.NUMBER_CLEARANCE + 4, y, 1, 0xFF000000), "the mark beyond");
    }

    @Test
    void crowdedTickNumbersArePushedApartAndKeptOnTheLine() {
        assertArrayEquals(new float[] {100, 114, 128}, TimelineView.spread(new float[] {100, 102, 104}, 14, 560));
        assertArrayEquals(new float[] {532, 546, 560}, TimelineView.spread(new float[] {555, 558, 560}, 14, 560));
        assertArrayEquals(new float[] {40, 300, 560}, TimelineView.spread(new float[] {40, 300, 560}, 14, 560),
                "numbers far apart stay over their ticks");
    }

    @Test
    void aBigDiskStaysAboveTheTimelinesBand() {
        AnimationModel animation = new AnimationModel(Layout.STAGE, Layout.STAGE);
        animation.press(300, 400);
        animation.press(450, 200);
        animation.key('0', 0, 0);
        for (int i = 0; i < 30; i++) {
            animation.key('+', 0, 0);
        }
        double radius = animation.keyframes().get(0).radius();
        double below = animation.timeline().y() + TimelineView.BAND_BELOW - 4;
        assertTrue(400 + radius > below, "the disk reaches into the band: radius " + radius);
        PGraphics g = render(animation);
        assertEquals(0xFFF8F8F8, Offscreen.pixel(g, 250, (int) below), "the band hides the disk");
        assertFalse(Pixels.close(Offscreen.pixel(g, 250, 440), 0xFFFFFFFF, 4), "which is drawn above the band");
    }

    @Test
    void theSnapshotNamesTheAngleUnitAndGivesNoSelectionAsAbsent() {
        AnimationModel animation = fourInARow();
        AnimationView view = new AnimationView(animation, Offscreen.FONTS, Layout.STAGE, Layout.STAGE);
        JSONObject json = JSONObject.parse(view.snapshot().toString());
        assertEquals(3, json.getInt("selected"));
        // radians, named so, that a reopened file has the very same bits (degrees would round)
        assertEquals(Math.PI / 2, json.getJSONArray("keyframes").getJSONObject(2).getDouble("angleRadians"), 1e-15,
                "keyframe 2 is turned 2 x 45 degrees");
        animation.key('\b', 0, 0);
        assertFalse(JSONObject.parse(view.snapshot().toString()).hasKey("selected"), view.snapshot().toString());
    }
}
