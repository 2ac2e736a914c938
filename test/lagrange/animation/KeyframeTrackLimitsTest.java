package lagrange.animation;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import lagrange.mode.Area;
import org.junit.jupiter.api.Test;

/** The track's limits: the largest radius, retiming to the edge of what is allowed, stacked keyframes. */
class KeyframeTrackLimitsTest {

    @Test
    void theLargestRadiusIsAQuarterOfTheShorterSideAndRefusalsChangeNothing() {
        KeyframeTrack track = new KeyframeTrack(new Area(0, 0, 400, 200));
        assertEquals(50, track.maxRadius(), "200 / 4");
        track.add(100, 100);
        assertEquals("", track.resize(0, 30), "20 + 30 = 50: at the largest exactly");
        assertEquals(50, track.get(0).radius());
        String refusal = track.resize(0, 1);
        assertEquals("keyframe 0 is as large as it gets (radius at most 50 pixels, so that there is room beside it)",
                refusal);
        assertEquals(50, track.get(0).radius(), "refused: unchanged");
        assertEquals("", track.resize(0, -45), "down to the smallest exactly");
        assertEquals(KeyframeTrack.MIN_RADIUS, track.get(0).radius());
        assertEquals("keyframe 0 is as small as it gets (radius at least 5 pixels)", track.resize(0, -1));
        assertEquals(KeyframeTrack.MIN_RADIUS, track.get(0).radius());
        assertEquals(KeyframeTrack.MIN_RADIUS, new KeyframeTrack(new Area(0, 0, 8, 8)).maxRadius(),
                "never below the smallest");
        assertEquals(25, new KeyframeTrack(new Area(10, 20, 110, 520)).maxRadius(), "the width, 100, is the shorter");
        assertEquals(25, new KeyframeTrack(new Area(10, 20, 510, 120)).maxRadius(), "the height, 100, is the shorter");
    }

    @Test
    void retimingReachesZeroAndStopsOneStepBeforeANeighbour() {
        KeyframeTrack track = new KeyframeTrack(Area.window(600, 600));
        track.add(100, 100);
        track.add(300, 100);
        assertEquals("", track.retime(1, -1));
        for (int step = 0; step < 8; step++) {
            assertEquals("", track.retime(1, -1));
        }
        assertEquals(List.of(0.0, 0.1), track.keyframes().stream().map(Keyframe::time).toList());
        assertEquals("keyframe 1 cannot move to 0.0 s: keyframe 0 is there, and times stay distinct and in order",
                track.retime(1, -1));
        assertEquals("keyframe 0 is at 0 s: the timeline starts there", track.retime(0, -1));
        assertEquals("", track.retime(1, 1));
        assertEquals("", track.retime(0, 1), "keyframe 0 may move later, but not onto keyframe 1");
        assertTrue(track.retime(0, 1).contains("keyframe 1 is there"));
        assertEquals(0.1, track.get(0).time());
        // a keyframe retimed from 0.1 s back to exactly 0 s is allowed
        assertEquals("", track.retime(0, -1));
        assertEquals(0, track.get(0).time());
    }

    @Test
    void stackedKeyframesAreFoundAndThePressTakesTheOneOnTop() {
        KeyframeTrack track = new KeyframeTrack(Area.window(600, 600));
        track.add(100, 100);
        track.add(300, 300);
        track.add(310, 300);
        assertEquals(2, track.under(1, 10), "keyframe 2 is 10 pixels from keyframe 1");
        assertEquals(-1, track.under(1, 9.5));
        assertEquals(-1, track.under(0, 50));
        track.move(0, 300, 300);
        assertEquals(1, track.under(0, 10), "the nearest of two within reach");
        assertEquals(1, track.hit(300, 300), "of keyframes 0 and 1 stacked exactly, the later, drawn on top");
        assertEquals(2, track.hit(312, 300));
        // overlapping disks one above the other: the nearer centre in y decides
        KeyframeTrack column = new KeyframeTrack(Area.window(600, 600));
        column.add(100, 100);
        column.add(100, 130);
        assertEquals(0, column.hit(100, 110));
        assertEquals(1, column.hit(100, 118));
    }
}
