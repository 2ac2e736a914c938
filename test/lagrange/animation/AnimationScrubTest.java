package lagrange.animation;

import static lagrange.animation.AnimationFixtures.threeKeyframes;
import static lagrange.animation.AnimationFixtures.type;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import lagrange.mode.Mode.Arrow;
import org.junit.jupiter.api.Test;

/** The timeline scrubbed with the mouse, and the time stepped with LEFT and RIGHT. */
class AnimationScrubTest {

    /** The three keyframes at 0, 1, 2 s on the window's timeline, from x = 40 to 560. */
    private static double x(AnimationModel model, double t) {
        return model.timeline().x(t, model.firstTime(), model.lastTime());
    }

    @Test
    void aPressOnTheTimelineSetsTheTimeThereAndPauses() {
        AnimationModel model = threeKeyframes();
        type(model, " ");
        assertTrue(model.isPlaying());
        Timeline line = model.timeline();
        model.press(x(model, 0.5), line.y() + Timeline.REACH);
        assertFalse(model.isPlaying(), "scrubbing pauses");
        assertEquals(0.5, model.time(), 1e-12);
        assertEquals(3, model.keyframes().size(), "no keyframe added on the timeline");
        assertEquals(model.blend().drawablePoseAt(0.5), model.pose(), "the disk jumps to its pose");
        model.drag(x(model, 1.5), line.y() + 100);
        assertEquals(1.5, model.time(), 1e-12, "a drag goes on along the timeline, whatever its height");
        model.drag(-500, line.y());
        assertEquals(0, model.time(), "clamped to the first keyframe");
        model.drag(5000, line.y());
        assertEquals(2, model.time(), "and to the last");
        model.release();
        model.drag(x(model, 1), line.y());
        assertEquals(2, model.time(), "no scrub after release");
        assertEquals(2, model.selected(), "the selection stays");
        assertEquals(500, model.keyframes().get(2).x(), "no keyframe moved");
    }

    @Test
    void aPressJustOffTheTimelineIsNotAScrub() {
        AnimationModel model = threeKeyframes();
        type(model, "1");
        model.press(x(model, 0.5), model.timeline().y() - Timeline.REACH - 1);
        assertEquals(4, model.keyframes().size(), "above the reach: a new keyframe");
        AnimationModel empty = new AnimationModel(600, 600);
        empty.press(300, empty.timeline().y());
        assertEquals(1, empty.keyframes().size(), "no timeline is drawn without keyframes: a press there adds one");
    }

    @Test
    void leftAndRightStepTheTimeByAThirtiethOfASecondPaused() {
        AnimationModel model = threeKeyframes();
        type(model, "1 ");
        assertTrue(model.isPlaying());
        model.arrow(Arrow.RIGHT);
        assertFalse(model.isPlaying(), "an arrow pauses");
        assertEquals(1 + AnimationModel.TIME_STEP, model.time(), 1e-12);
        model.arrow(Arrow.LEFT);
        model.arrow(Arrow.LEFT);
        assertEquals(1 - AnimationModel.TIME_STEP, model.time(), 1e-12);
        model.arrow(Arrow.UP);
        model.arrow(Arrow.DOWN);
        assertEquals(1 - AnimationModel.TIME_STEP, model.time(), 1e-12, "up and down step nothing");
        for (int i = 0; i < 40; i++) {
            model.arrow(Arrow.LEFT);
        }
        assertEquals(0, model.time(), "not before the first keyframe");
        for (int i = 0; i < 80; i++) {
            model.arrow(Arrow.RIGHT);
        }
        assertEquals(2, model.time(), "nor after the last");
        assertEquals(model.keyframes().get(2), model.pose().orElseThrow());
    }

    @Test
    void anArrowWithoutKeyframesSaysWhyAndTheNextActionClearsIt() {
        AnimationModel model = new AnimationModel(600, 600);
        model.arrow(Arrow.RIGHT);
        assertTrue(model.message().startsWith("no time to step yet"), model.message());
        model.arrow(Arrow.UP);
        assertEquals("click to add keyframes", model.message());
        model.press(300, 300);
        type(model, "5");
        assertTrue(model.message().contains("only keyframe 0"), model.message());
        model.arrow(Arrow.LEFT);
        assertTrue(model.message().contains("stands still"), "the refusal is gone: " + model.message());
    }
}
