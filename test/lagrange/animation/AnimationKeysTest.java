package lagrange.animation;

import static lagrange.animation.AnimationFixtures.threeKeyframes;
import static lagrange.animation.AnimationFixtures.times;
import static lagrange.animation.AnimationFixtures.type;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;

/** The keys that edit the selected keyframe, and their refusals. */
class AnimationKeysTest {

    @Test
    void keysEditTheSelectedKeyframe() {
        AnimationModel model = threeKeyframes();
        type(model, "1");
        assertEquals(1, model.selected());
        assertEquals(1, model.time());
        Keyframe before = model.keyframes().get(1);
        type(model, "++");
        assertEquals(before.radius() + 2 * AnimationModel.RADIUS_STEP, model.keyframes().get(1).radius());
        type(model, "-");
        assertEquals(before.radius() + AnimationModel.RADIUS_STEP, model.keyframes().get(1).radius());
        type(model, "aaA");
        assertEquals(before.angle() + AnimationModel.ANGLE_STEP, model.keyframes().get(1).angle(), 1e-15);
        type(model, "c");
        assertEquals(KeyframeStyle.recoloured(before).red(), model.keyframes().get(1).red());
        type(model, "]]");
        assertEquals(12 / 10.0, model.keyframes().get(1).time());
        assertEquals(12 / 10.0, model.time(), 0, "the time follows the retimed keyframe");
        assertEquals(model.keyframes().get(1), model.pose().orElseThrow());
        assertEquals(before.x(), model.keyframes().get(1).x(), "position untouched");
    }

    @Test
    void editsThatWouldBringTwoTimesTogetherAreRefusedWithAMessage() {
        AnimationModel model = threeKeyframes();
        type(model, "1" + "]".repeat(9));
        assertEquals(List.of(0.0, 1.9, 2.0), times(model));
        type(model, "]");
        assertEquals(List.of(0.0, 1.9, 2.0), times(model), "equal times refused");
        assertTrue(model.message().contains("keyframe 2 is there"), model.message());
        type(model, "]]]]");
        assertEquals(List.of(0.0, 1.9, 2.0), times(model), "no swap past keyframe 2 either");
        type(model, "z");
        assertEquals("", model.message(), "any next key clears the message, also one the mode ignores");
        type(model, "]");
        type(model, "[");
        assertEquals("", model.message(), "the next action clears the message");
        assertEquals(List.of(0.0, 1.8, 2.0), times(model));
        type(model, "0[");
        assertTrue(model.message().contains("starts there"), model.message());
        assertEquals(0, model.keyframes().get(0).time());
    }

    @Test
    void keysThatNeedASelectionSaySo() {
        AnimationModel model = threeKeyframes();
        type(model, "1\b");
        assertEquals(-1, model.selected());
        type(model, "+");
        assertTrue(model.message().startsWith("select a keyframe first"), model.message());
        type(model, "7");
        assertTrue(model.message().contains("numbered 0 to 1"), model.message());
        assertEquals(-1, model.selected());
    }

    @Test
    void backspaceDeletesTheSelectedKeyframeDownToNone() {
        AnimationModel model = threeKeyframes();
        type(model, "1\b");
        assertEquals(List.of(0.0, 2.0), times(model));
        assertEquals(-1, model.selected());
        type(model, "0\u007f0\b");
        assertTrue(model.keyframes().isEmpty());
        assertTrue(model.pose().isEmpty());
        assertEquals(0, model.path().size());
        assertEquals("click to add keyframes", model.message());
    }

    @Test
    void upperCaseKeysWithoutAMeaningOfTheirOwnActAsLowerCase() {
        AnimationModel model = threeKeyframes();
        type(model, "G");
        assertEquals(KeyframeBlend.Scheme.LOCAL, model.scheme());
        Keyframe before = model.keyframes().get(2);
        type(model, "C");
        assertEquals(KeyframeStyle.recoloured(before).red(), model.keyframes().get(2).red());
        type(model, "A");
        assertEquals(before.angle() - AnimationModel.ANGLE_STEP, model.keyframes().get(2).angle(), 1e-15,
                "'A' keeps its own meaning: the other way");
    }

    @Test
    void plusStopsAtTheLargestRadiusWithAMessage() {
        AnimationModel model = threeKeyframes();
        for (int i = 0; i < 100; i++) {
            type(model, "+");
        }
        double largest = model.keyframes().get(2).radius();
        assertTrue(largest <= model.maxRadius() && largest > model.maxRadius() - AnimationModel.RADIUS_STEP,
                largest + " of " + model.maxRadius());
        assertTrue(model.message().startsWith("keyframe 2 is as large as it gets"), model.message());
        type(model, "-");
        assertEquals(largest - AnimationModel.RADIUS_STEP, model.keyframes().get(2).radius());
        assertEquals("", model.message());
        for (int i = 0; i < 100; i++) {
            type(model, "-");
        }
        assertEquals(KeyframeTrack.MIN_RADIUS, model.keyframes().get(2).radius());
        assertTrue(model.message().startsWith("keyframe 2 is as small as it gets"), model.message());
    }

    @Test
    void aKeyframeDraggedOntoAnotherIsSaidUntilItMovesOff() {
        AnimationModel model = threeKeyframes();
        model.press(500, 150);
        model.drag(300 + AnimationModel.STACKED, 400);
        assertEquals("keyframe 2 is on keyframe 1: drag it off, or type a digit to select either", model.message());
        model.drag(301 + AnimationModel.STACKED, 400);
        assertEquals("", model.message(), "just off: the numbers no longer meet");
        model.drag(300, 400);
        model.release();
        model.press(300, 400);
        assertEquals(2, model.selected(), "of two stacked, the press takes the one drawn on top");
        type(model, "1");
        assertTrue(model.message().startsWith("keyframe 1 is on keyframe 2"), model.message());
        type(model, "0");
        assertEquals("", model.message(), "keyframe 0 stands alone");
        model.press(300, 400); // keyframe 2, back where it was
        model.drag(500, 150);
        model.release();
        model.press(100, 100);
        model.drag(300, 400);
        model.release();
        assertTrue(model.message().startsWith("keyframe 0 is on keyframe 1"), "keyframe 0 is one too: " + model.message());
        type(model, "1");
        assertTrue(model.message().startsWith("keyframe 1 is on keyframe 0"), "so is keyframe 0: " + model.message());
    }

    @Test
    void everyKeyOnAnEmptyAnimationSaysWhatToDoFirst() {
        AnimationModel model = new AnimationModel(600, 600);
        type(model, "+");
        assertEquals("click to add a keyframe first", model.message());
        type(model, "0");
        assertEquals("no keyframes yet: click to add one", model.message());
        AnimationModel three = threeKeyframes();
        type(three, "9");
        assertEquals("no keyframe 9: they are numbered 0 to 2", three.message(), "9, the last digit, is a digit too");
        assertEquals(2, three.selected());
    }

    @Test
    void aFirstKeyframeRetimedLaterMovesTheTimelinesStart() {
        AnimationModel model = threeKeyframes();
        type(model, "0]]]]]");
        assertEquals(0.5, model.firstTime());
        assertEquals(0.5, model.time());
        model.press(model.timeline().left() - 10, model.timeline().y());
        assertEquals(0.5, model.time(), "the timeline's left end is the first keyframe's time");
    }
}
