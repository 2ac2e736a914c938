package lagrange.animation;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import lagrange.mode.Area;
import org.junit.jupiter.api.Test;

class KeyframeTrackTest {

    /** Keyframes at (100, 100), (300, 300), (500, 100) at 0, 1, 2 s. */
    private static KeyframeTrack threeKeyframes() {
        KeyframeTrack track = new KeyframeTrack(Area.window(600, 600));
        assertEquals("", track.add(100, 100));
        assertEquals("", track.add(300, 300));
        assertEquals("", track.add(500, 100));
        return track;
    }

    private static List<Double> times(KeyframeTrack track) {
        return track.keyframes().stream().map(Keyframe::time).toList();
    }

    @Test
    void addsKeyframesOneSecondApartInsideTheWindow() {
        KeyframeTrack track = threeKeyframes();
        assertEquals(List.of(0.0, 1.0, 2.0), times(track));
        assertTrue(track.add(-40, 700).contains("click in the drawing area"), "far outside: refused");
        assertEquals(3, track.size());
        assertEquals("", track.add(-15, 610));
        assertEquals(0, track.get(3).x(), "just outside: pulled in");
        assertEquals(599, track.get(3).y());
        assertEquals(KeyframeStyle.newKeyframe(1, 1, 300, 300), track.get(1));
    }

    @Test
    void refusesMoreThanTheMaximum() {
        KeyframeTrack track = new KeyframeTrack(Area.window(600, 600));
        for (int i = 0; i < KeyframeTrack.MAX_KEYFRAMES; i++) {
            assertEquals("", track.add(50 * i, 50));
        }
        String refusal = track.add(300, 500);
        assertTrue(refusal.contains("at most 10"), refusal);
        assertEquals(KeyframeTrack.MAX_KEYFRAMES, track.size());
    }

    @Test
    void hitPicksTheDiskWithTheNearestCentre() {
        KeyframeTrack track = new KeyframeTrack(Area.window(600, 600));
        track.add(100, 100);
        track.add(130, 100); // radius 32, overlapping the first (radius 20)
        assertEquals(0, track.hit(110, 100));
        assertEquals(1, track.hit(120, 100));
        assertEquals(1, track.hit(160, 100));
        assertEquals(-1, track.hit(100, 130));
    }

    @Test
    void retimingMovesOnTheGridUntilANeighbour() {
        KeyframeTrack track = threeKeyframes();
        for (int step = 1; step <= 9; step++) {
            assertEquals("", track.retime(1, 1));
        }
        assertEquals(19 / 10.0, track.get(1).time(), 0, "on the grid, not 1 + 9 * 0.1 with its round-off");
        String refusal = track.retime(1, 1);
        assertTrue(refusal.contains("keyframe 2 is there"), refusal);
        assertEquals(List.of(0.0, 1.9, 2.0), times(track));
        assertTrue(track.retime(2, -1).contains("keyframe 1 is there"));
        assertTrue(track.retime(0, -1).contains("starts there"));
        assertEquals(List.of(0.0, 1.9, 2.0), times(track));
        assertEquals("", track.retime(2, 1));
        assertEquals(2.1, track.get(2).time(), 0);
        assertThrows(IllegalArgumentException.class, () -> track.retime(1, 2));
    }

    @Test
    void aNewKeyframeAfterARetimedLastOneStaysOnTheGrid() {
        KeyframeTrack track = threeKeyframes();
        track.retime(2, 1);
        track.add(50, 500);
        assertEquals(31 / 10.0, track.get(3).time(), 0);
    }

    @Test
    void resizingStopsAtTheSmallestRadius() {
        KeyframeTrack track = threeKeyframes();
        assertEquals("", track.resize(0, 5));
        assertEquals(25, track.get(0).radius());
        for (int step = 0; step < 4; step++) {
            assertEquals("", track.resize(0, -5));
        }
        assertEquals(KeyframeTrack.MIN_RADIUS, track.get(0).radius());
        assertTrue(track.resize(0, -5).contains("as small as it gets"));
        assertEquals(KeyframeTrack.MIN_RADIUS, track.get(0).radius());
    }

    @Test
    void movesTurnsRecoloursAndRemoves() {
        KeyframeTrack track = threeKeyframes();
        track.move(1, 650, -10);
        assertEquals(599, track.get(1).x());
        assertEquals(0, track.get(1).y());
        double angle = track.get(1).angle();
        track.turn(1, Math.PI / 12);
        assertEquals(angle + Math.PI / 12, track.get(1).angle());
        track.recolour(1);
        assertEquals(KeyframeStyle.recoloured(KeyframeStyle.newKeyframe(1, 0, 0, 0)).red(), track.get(1).red());
        track.remove(1);
        assertEquals(List.of(0.0, 2.0), times(track));
        assertThrows(IndexOutOfBoundsException.class, () -> track.remove(5));
    }

    @Test
    void snapshotsAreUnmodifiableAndTheWindowMustBeReal() {
        KeyframeTrack track = threeKeyframes();
        assertThrows(UnsupportedOperationException.class, () -> track.keyframes().clear());
        assertThrows(IllegalArgumentException.class, () -> Area.window(0, 600));
        assertThrows(IllegalArgumentException.class, () -> Area.window(600, Double.NaN));
    }
}
