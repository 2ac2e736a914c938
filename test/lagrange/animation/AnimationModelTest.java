package lagrange.animation;

import static lagrange.animation.AnimationFixtures.MOUSE;
import static lagrange.animation.AnimationFixtures.threeKeyframes;
import static lagrange.animation.AnimationFixtures.times;
import static lagrange.animation.AnimationFixtures.type;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import lagrange.animation.KeyframeBlend.Scheme;
import org.junit.jupiter.api.Test;

/** Adding, selecting and dragging keyframes, and what the mode says about them. */
class AnimationModelTest {

    @Test
    void anEmptyAnimationSaysWhatToDo() {
        AnimationModel model = new AnimationModel(600, 600);
        assertEquals("animation", model.name());
        assertEquals("click to add keyframes", model.message());
        assertEquals(-1, model.selected());
        assertTrue(model.pose().isEmpty());
        assertEquals(0, model.path().size());
        assertEquals(0, model.time());
        assertEquals(Scheme.GLOBAL, model.scheme());
        model.key(' ', MOUSE, MOUSE);
        assertTrue(model.message().contains("nothing to play yet"), model.message());
        assertFalse(model.isPlaying(), "no keyframes: nothing plays, and nothing starts on the first click");
        model.advance(0.5);
        assertEquals(0, model.time());
        assertTrue(model.help().lines().count() <= 2, model.help());
        for (String action : List.of("click", "0-9", "+ / -", "c:", "a / A", "[ / ]", "g:", "SPACE", "BACKSPACE")) {
            assertTrue(model.help().contains(action), action);
        }
        assertFalse(model.help().contains("snap") || model.help().contains("TAB"),
                "the keys every mode shares are the header's, not the mode's help");
    }

    @Test
    void pressesOnEmptySpaceAddKeyframesOneSecondApartAndSelectThem() {
        AnimationModel model = threeKeyframes();
        assertEquals(List.of(0.0, 1.0, 2.0), times(model));
        assertEquals(300, model.keyframes().get(1).x());
        assertEquals(400, model.keyframes().get(1).y());
        assertEquals(KeyframeStyle.DEFAULT_RADIUS, model.keyframes().get(0).radius());
        assertEquals(2, model.selected());
        assertEquals(2, model.time(), 0, "paused, the time follows the selection");
        assertEquals("", model.message());
        assertEquals(AnimationModel.PATH_SAMPLES, model.path().size());
        assertThrows(UnsupportedOperationException.class, () -> model.keyframes().clear());
    }

    @Test
    void oneKeyframeStandsStill() {
        AnimationModel model = new AnimationModel(600, 600);
        model.press(200, 250);
        assertTrue(model.message().contains("stands still"), model.message());
        type(model, " ");
        model.advance(0.75);
        assertEquals(0, model.time());
        assertEquals(model.keyframes().get(0), model.pose().orElseThrow());
        assertEquals(1, model.path().size());
    }

    @Test
    void pressOnADiskSelectsAndDragMovesItKeepingTheGrabbedPoint() {
        AnimationModel model = threeKeyframes();
        model.press(108, 94);
        assertEquals(3, model.keyframes().size(), "no keyframe added");
        assertEquals(0, model.selected());
        assertEquals(0, model.time());
        model.drag(208, 144);
        assertEquals(200, model.keyframes().get(0).x());
        assertEquals(150, model.keyframes().get(0).y());
        assertEquals(200, model.pose().orElseThrow().x(), "the pose at the selected keyframe's time follows it");
        model.drag(-50, 900);
        assertEquals(0, model.keyframes().get(0).x(), "clamped into the window");
        assertEquals(599, model.keyframes().get(0).y());
        model.release();
        model.drag(300, 300);
        assertEquals(0, model.keyframes().get(0).x(), "no drag after release");
    }

    @Test
    void choosingAnotherKeyframeByNumberEndsTheDrag() {
        AnimationModel model = threeKeyframes();
        model.press(100, 100);
        type(model, "1");
        model.drag(250, 250);
        assertEquals(100, model.keyframes().get(0).x());
        assertEquals(300, model.keyframes().get(1).x());
    }

    @Test
    void aPressPastTheMaximumIsRefusedWithAMessage() {
        AnimationModel model = new AnimationModel(600, 600);
        for (int i = 0; i < KeyframeTrack.MAX_KEYFRAMES; i++) {
            model.press(30 + 60 * i, 300);
            model.release();
        }
        model.press(300, 550);
        assertEquals(KeyframeTrack.MAX_KEYFRAMES, model.keyframes().size());
        assertTrue(model.message().startsWith("at most"), model.message());
        model.press(30, 300);
        assertEquals("", model.message());
        assertEquals(0, model.selected());
    }

    @Test
    void theWindowMustHaveASize() {
        assertThrows(IllegalArgumentException.class, () -> new AnimationModel(-600, 600));
        assertThrows(IllegalArgumentException.class, () -> new AnimationModel(600, 0));
    }
}
