package lagrange.animation;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

class PlaybackTest {

    private static Playback playingFrom(double time) {
        Playback playback = new Playback();
        playback.seek(time);
        playback.toggle();
        return playback;
    }

    @Test
    void startsPausedAtZeroAndToggles() {
        Playback playback = new Playback();
        assertFalse(playback.isPlaying());
        assertEquals(0, playback.time());
        playback.toggle();
        assertTrue(playback.isPlaying());
        playback.toggle();
        assertFalse(playback.isPlaying());
    }

    @ParameterizedTest
    @CsvSource({
        // loop [1, 3]: time = 1 + (time + seconds - 1) mod 2
        "1,   0.5,  1.5",
        "1.5, 1.25, 2.75",
        "2.5, 1,    1.5",
        "3,   0.25, 1.25",
        "2,   1,    1",
        "1,   9.5,  2.5",
    })
    void playingLoopsFromTheFirstKeyframeToTheLast(double from, double seconds, double expected) {
        Playback playback = playingFrom(from);
        playback.advance(seconds, 1, 3);
        assertEquals(expected, playback.time(), 1e-12 * 3);
    }

    @Test
    void manySmallStepsGoRoundTheLoop() {
        Playback playback = playingFrom(0);
        for (int frame = 0; frame < 150; frame++) {
            playback.advance(1.0 / 60, 0, 2);
        }
        // 2.5 s of frames round a 2 s loop
        assertEquals(0.5, playback.time(), 150 * 1e-15 * 2);
    }

    @Test
    void pausedOrSingleKeyframeTimeStandsStill() {
        Playback paused = new Playback();
        paused.seek(1.5);
        paused.advance(0.5, 1, 3);
        assertEquals(1.5, paused.time());
        Playback single = playingFrom(2);
        single.advance(0.5, 2, 2);
        assertEquals(2, single.time());
    }

    @Test
    void refusesTimeGoingBackOrNotFinite() {
        Playback playback = playingFrom(1);
        assertThrows(IllegalArgumentException.class, () -> playback.advance(-0.1, 0, 2));
        assertThrows(IllegalArgumentException.class, () -> playback.advance(Double.NaN, 0, 2));
        assertThrows(IllegalArgumentException.class, () -> playback.advance(Double.POSITIVE_INFINITY, 0, 2));
        assertThrows(IllegalArgumentException.class, () -> playback.advance(0.1, 2, 0));
        assertThrows(IllegalArgumentException.class, () -> playback.seek(Double.NaN));
        assertEquals(1, playback.time());
    }

    @Test
    void keepWithinClampsTheTime() {
        Playback playback = playingFrom(5);
        playback.keepWithin(0, 2);
        assertEquals(2, playback.time());
        playback.keepWithin(3, 4);
        assertEquals(3, playback.time());
    }

    @Test
    void aLoopThatDoesNotStartAtZeroLoopsWithinItsBounds() {
        Playback playback = playingFrom(0.5);
        playback.advance(0.25, 1, 4);
        assertEquals(1.25, playback.time(), 1e-15, "a time before the loop starts from the loop's start");
        playback.advance(3, 1, 4);
        assertEquals(1.25, playback.time(), 1e-12, "3 s round a 3 s loop");
        playback.advance(2.75, 1, 4);
        assertEquals(1, playback.time(), 1e-12, "at the loop's end it starts over");
    }

    @Test
    void notFiniteBoundsAreRefused() {
        Playback playback = playingFrom(2);
        assertThrows(IllegalArgumentException.class, () -> playback.advance(0.1, Double.NaN, 4));
        assertThrows(IllegalArgumentException.class, () -> playback.advance(0.1, 1, Double.NaN));
        assertThrows(IllegalArgumentException.class, () -> playback.advance(0.1, Double.NEGATIVE_INFINITY, 4));
        assertEquals(2, playback.time());
    }

    @Test
    void pauseStopsTheClockAndStaysPaused() {
        Playback playback = playingFrom(1);
        playback.pause();
        assertFalse(playback.isPlaying());
        playback.pause();
        assertFalse(playback.isPlaying());
        playback.advance(0.5, 0, 2);
        assertEquals(1, playback.time());
    }

    @Test
    void roundOffThatLandsExactlyOnTheLoopsEndStartsItOver() {
        // 0.9 + (1.0 + 0.3 - 0.9) mod (1.1 - 0.9) is exactly 1.1 in doubles: the loop starts over at 0.9
        Playback playback = playingFrom(1.0);
        playback.advance(0.3, 0.9, 1.1);
        assertEquals(0.9, playback.time());
    }

    @Test
    void aSingleKeyframeHoldsTheTimeWhereverItIs() {
        Playback playback = playingFrom(1);
        playback.advance(0.5, 2, 2);
        assertEquals(1, playback.time(), "first == last: nothing moves, not even onto the keyframe");
    }
}
