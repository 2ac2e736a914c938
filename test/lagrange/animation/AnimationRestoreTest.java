package lagrange.animation;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import lagrange.animation.KeyframeBlend.Scheme;
import lagrange.mode.Area;
import org.junit.jupiter.api.Test;

/** A saved animation comes back by the keyframes' own rules, or is refused and changes nothing. */
class AnimationRestoreTest {

    private static final Area AREA = new Area(25, 109, 575, 455);
    private final AnimationModel animation = new AnimationModel(AREA, Timeline.atBottom(600, 600));

    private static Keyframe k(double time, double x, double y) {
        return new Keyframe(time, x, y, 20, 230, 57, 70, 0.5);
    }

    private static AnimationState state(Scheme scheme, double time, boolean playing, int selected, Keyframe... keyframes) {
        return new AnimationState(List.of(keyframes), scheme, time, playing, selected);
    }

    private String described() {
        return animation.keyframes() + " " + animation.scheme() + " t=" + animation.time() + " playing="
                + animation.isPlaying() + " selected=" + animation.selected();
    }

    @Test
    void keyframesSchemeTimePlayingAndSelectionComeBack() {
        animation.press(300, 300);
        animation.press(300, 300); // grabs the keyframe: opening must end the grab
        animation.key('x', 0, 0);
        assertEquals("", animation.restore(state(Scheme.LOCAL, 1.25, true, 1, k(0, 100, 200), k(1, 200, 300),
                k(2.5, 300, 200))));
        assertEquals(List.of(k(0, 100, 200), k(1, 200, 300), k(2.5, 300, 200)), animation.keyframes());
        assertEquals(Scheme.LOCAL, animation.scheme());
        assertEquals(1.25, animation.time());
        assertTrue(animation.isPlaying());
        assertEquals(1, animation.selected());
        assertEquals("", animation.message());
        assertEquals(AnimationModel.PATH_SAMPLES, animation.path().size(), "the path is rebuilt");
        animation.drag(500, 400);
        assertEquals(k(0, 100, 200), animation.keyframes().get(0), "the grab before opening holds nothing");
        animation.advance(0.5);
        assertEquals(1.75, animation.time(), 1e-12, "it plays on");
    }

    @Test
    void aPausedTimeAwayFromTheSelectedKeyframeStaysAndGlobalComesBack() {
        animation.key('g', 0, 0);
        animation.press(300, 300);
        animation.key(' ', 0, 0);
        assertEquals("", animation.restore(state(Scheme.GLOBAL, 0.5, false, 0, k(0, 100, 200), k(1, 200, 300))));
        assertEquals(Scheme.GLOBAL, animation.scheme());
        assertFalse(animation.isPlaying());
        assertEquals(0.5, animation.time());
        assertEquals(0, animation.selected());
    }

    @Test
    void aTimeOutsideTheKeyframesIsRefusedByNameNotClampedAndNoKeyframesIsAllowed() {
        String before = described();
        assertEquals("time is 7 s: the current time lies within the keyframes' times, 0 to 1 s",
                animation.restore(state(Scheme.GLOBAL, 7, false, -1, k(0, 100, 200), k(1, 200, 300))));
        assertEquals("time is -0.5 s: the current time lies within the keyframes' times, 0 to 1 s",
                animation.restore(state(Scheme.GLOBAL, -0.5, false, -1, k(1, 100, 200), k(0, 200, 300))),
                "the earliest and latest time, whatever the order");
        assertEquals(before, described());
        assertEquals("", animation.restore(state(Scheme.GLOBAL, 0.25, false, -1, k(0, 100, 200), k(1, 200, 300))));
        assertEquals(0.25, animation.time(), "any time within, as it is");
        assertEquals("time is 0.5 s: the current time lies within the keyframes' times, 0 to 0 s",
                animation.restore(state(Scheme.GLOBAL, 0.5, true, -1)));
        assertEquals("", animation.restore(state(Scheme.GLOBAL, 0, true, -1)));
        assertEquals(List.of(), animation.keyframes());
        assertTrue(animation.isPlaying());
    }

    @Test
    void centresOnTheStageButOffTheAreaAreMovedInAndTheMoveIsSaid() {
        assertEquals("", animation.restore(state(Scheme.GLOBAL, 0, false, -1, k(0, 5, 89), k(1, 595, 475))));
        assertEquals(List.of(k(0, 25, 109), k(1, 575, 455)), animation.keyframes());
        assertEquals("keyframes[0] moved from (5, 89) to (25, 109) (and 1 other point), into the drawing area "
                + "25..575 x 109..455", animation.message());
        assertEquals("", animation.restore(state(Scheme.GLOBAL, 0, false, -1, k(0, 0, 0), k(1, 599, 599))),
                "the stage's corners");
        assertEquals(List.of(k(0, 25, 109), k(1, 575, 455)), animation.keyframes());
        assertEquals("", animation.restore(state(Scheme.GLOBAL, 0, false, -1, k(0, 100, 200))));
        assertEquals("one keyframe stands still: click to add another", animation.message(), "nothing moved, nothing said");
    }

    @Test
    void aRefusedStateChangesNothing() {
        animation.press(300, 300);
        animation.key('g', 0, 0);
        String before = described();
        assertRefused("keyframes[0] at (-0.5, 200) is off the window (0..599 x 0..599)", k(0, -0.5, 200));
        assertRefused("keyframes[1] at (200, 1.0E308) is off the window", k(0, 100, 200), k(1, 200, 1e308));
        assertRefused("keyframes[0] at (599.5, 200) is off the window", k(0, 599.5, 200));
        assertRefused("keyframes[0] at (100, -1) is off the window", k(0, 100, -1));
        assertRefused("keyframes[0].radius is 4.9: a keyframe's radius is 5 to 86.5 pixels", k(0, 100, 200).withRadius(4.9));
        assertRefused("keyframes[0].radius is 86.6: a keyframe's radius is 5 to 86.5 pixels",
                k(0, 100, 200).withRadius(86.6));
        assertRefused("keyframes[0]: red is 255.5: a colour channel must be in 0..255",
                k(0, 100, 200).withColor(255.5, 0, 0));
        assertRefused("blue is -1.0", k(0, 100, 200).withColor(0, 0, -1));
        assertRefused("keyframes[1].time is 0.35 s: times are at or after 0, on a grid of 0.1 s",
                k(0, 100, 200), k(0.35, 100, 200));
        assertRefused("keyframes[0].time is -0.1 s", k(-0.1, 100, 200));
        assertRefused("keyframes[1].time is 1 s, not after keyframe 0 at 1 s", k(1, 100, 200), k(1, 100, 200));
        assertRefused("keyframes[2].time is 0.5 s, not after keyframe 1 at 1 s",
                k(0, 100, 200), k(1, 100, 200), k(0.5, 100, 200));
        List<Keyframe> eleven = new ArrayList<>();
        for (int i = 0; i < 11; i++) {
            eleven.add(k(i, 100, 200));
        }
        assertRefused("keyframes: at most 10 keyframes, not 11", eleven.toArray(Keyframe[]::new));
        String refusal = animation.restore(state(Scheme.LOCAL, 0, false, 2, k(0, 100, 200), k(1, 100, 200)));
        assertEquals("selected is 2: it must be a keyframe, 0 to 1, or none", refusal);
        assertTrue(animation.restore(state(Scheme.LOCAL, 0, false, -2)).startsWith("selected is -2"));
        assertEquals(before, described());
    }

    @Test
    void theLargestAndSmallestRadiiOpen() {
        assertEquals("", animation.restore(state(Scheme.LOCAL, 0, false, -1, k(0, 100, 200).withRadius(86.5),
                k(1, 300, 300).withRadius(5))));
        assertEquals(86.5, animation.keyframes().get(0).radius());
        assertEquals(5, animation.keyframes().get(1).radius());
    }

    @Test
    void tenKeyframesAreAllowed() {
        List<Keyframe> ten = new ArrayList<>();
        for (int i = 0; i < 10; i++) {
            ten.add(k(i / 10.0, 100, 200).withRadius(KeyframeTrack.MIN_RADIUS));
        }
        assertEquals("", animation.restore(state(Scheme.LOCAL, 0, false, 9, ten.toArray(Keyframe[]::new))));
        assertEquals(10, animation.keyframes().size());
    }

    private void assertRefused(String part, Keyframe... keyframes) {
        double time = keyframes.length == 0 ? 0 : keyframes[0].time();
        String refusal = animation.restore(state(Scheme.LOCAL, time, false, -1, keyframes));
        assertTrue(refusal.contains(part), refusal);
    }
}
