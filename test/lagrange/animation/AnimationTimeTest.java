package lagrange.animation;

import static lagrange.animation.AnimationFixtures.threeKeyframes;
import static lagrange.animation.AnimationFixtures.type;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

/** The current time: playback, and the time after edits. */
class AnimationTimeTest {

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
}
