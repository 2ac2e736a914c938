package lagrange.animation;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertNotSame;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import lagrange.animation.KeyframeBlend.Scheme;
import org.junit.jupiter.api.Test;

class AnimationModelTest {

    private static final double MOUSE = 300;

    /** Presses on empty space at (100, 100), (300, 400), (500, 150): keyframes at 0, 1, 2 s. */
    private static AnimationModel threeKeyframes() {
        AnimationModel model = new AnimationModel(600, 600);
        model.press(100, 100);
        model.release();
        model.press(300, 400);
        model.release();
        model.press(500, 150);
        model.release();
        return model;
    }

    private static void type(AnimationModel model, String keys) {
        for (char key : keys.toCharArray()) {
            model.key(key, MOUSE, MOUSE);
        }
    }

    private static List<Double> times(AnimationModel model) {
        return model.keyframes().stream().map(Keyframe::time).toList();
    }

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
        assertTrue(model.message().contains("keyframe 2 is there"), "an unknown key is ignored");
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
    void gTogglesTheSchemeAndRebuildsThePathOnlyOnEdits() {
        AnimationModel model = new AnimationModel(600, 600);
        double[][] clicks = {{50, 300}, {150, 100}, {250, 500}, {350, 100}, {450, 500}, {550, 300}};
        for (double[] click : clicks) {
            model.press(click[0], click[1]);
            model.release();
        }
        PathSamples global = model.path();
        type(model, " ");
        model.advance(0.4);
        assertSame(global, model.path(), "not rebuilt per frame");
        type(model, "g");
        assertEquals(Scheme.LOCAL, model.scheme());
        assertNotSame(global, model.path());
        // at 0.5 s, halfway through the first interval, the two schemes differ
        int half = (AnimationModel.PATH_SAMPLES - 1) / 10;
        assertNotEquals(global.y(half), model.path().y(half));
        assertEquals(model.blend().poseAt(model.path().time(half)).orElseThrow().y(), model.path().y(half));
        type(model, "g");
        assertEquals(Scheme.GLOBAL, model.scheme());
    }

    /**
     * The lecture's "lack of local control": moving keyframe 1 of 7 changes the global path
     * everywhere, but the local path only where keyframe 1 is among the 4 around t (before 3 s).
     */
    @Test
    void movingOneKeyframeChangesTheLocalPathOnlyNearItAndTheGlobalPathEverywhere() {
        for (Scheme scheme : Scheme.values()) {
            AnimationModel model = new AnimationModel(600, 600);
            for (int k = 0; k < 7; k++) {
                model.press(50 + 80 * k, k % 2 == 0 ? 200 : 400);
                model.release();
            }
            if (scheme == Scheme.LOCAL) {
                type(model, "g");
            }
            PathSamples before = model.path();
            model.press(130, 400);
            model.drag(130, 300);
            model.release();
            PathSamples after = model.path();
            int changedAfterThree = 0;
            for (int i = 0; i < after.size(); i++) {
                if (after.time(i) > 3 && after.y(i) != before.y(i)) {
                    changedAfterThree++;
                }
            }
            if (scheme == Scheme.LOCAL) {
                assertEquals(0, changedAfterThree, "local: nothing after 3 s moves");
            } else {
                assertTrue(changedAfterThree > 0, "global: the path moves after 3 s too");
            }
            assertNotEquals(before.y(AnimationModel.PATH_SAMPLES / 8), after.y(AnimationModel.PATH_SAMPLES / 8),
                    "both move near keyframe 1");
        }
    }

    @Test
    void playbackLoopsFromTheFirstKeyframeToTheLast() {
        AnimationModel model = threeKeyframes();
        type(model, "0 ");
        assertTrue(model.isPlaying());
        model.advance(0.5);
        assertEquals(0.5, model.time(), 1e-15);
        model.advance(1.0);
        assertEquals(1.5, model.time(), 1e-15);
        model.advance(1.0);
        assertEquals(0.5, model.time(), 1e-15, "2.5 s round a 2 s loop");
        assertEquals(model.blend().drawablePoseAt(model.time()), model.pose());
        type(model, "1");
        assertEquals(0.5, model.time(), 1e-15, "selecting while playing leaves the clock alone");
        type(model, " ");
        assertFalse(model.isPlaying());
        model.advance(0.25);
        assertEquals(0.5, model.time(), 1e-15, "paused");
    }

    @Test
    void deletingTheLastKeyframeKeepsTheTimeInRange() {
        AnimationModel model = threeKeyframes();
        type(model, " ");
        model.advance(1.75);
        type(model, "2\b");
        assertEquals(1, model.time(), 0, "clamped to the new last time");
        assertTrue(model.pose().isPresent());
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
