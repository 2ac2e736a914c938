package lagrange.animation;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.List;
import java.util.Set;
import lagrange.animation.Keyframe.Attribute;
import lagrange.animation.KeyframeBlend.Scheme;
import org.junit.jupiter.api.Test;

class OvershootTest {

    /** Radius 20, 40, 20 and red 0, 100, 100 at 0, 1, 2 s; the rest fixed. */
    private static KeyframeBlend blend(Scheme scheme) {
        return new KeyframeBlend(List.of(
                new Keyframe(0, 0, 0, 20, 0, 50, 50, 0),
                new Keyframe(1, 0, 0, 40, 100, 50, 50, 0),
                new Keyframe(2, 0, 0, 20, 100, 50, 50, 0)), scheme);
    }

    @Test
    void aQuadraticThroughThreeValuesLeavesTheirRangeOnlyWhereItSwings() {
        // red(t) = -50 t^2 + 150 t: 112.5 at t = 1.5, above the keyframes' 100
        assertEquals(Set.of(Attribute.RED), Overshoot.at(blend(Scheme.GLOBAL), 1.5));
        // radius(t) = -20 t^2 + 40 t + 20 stays within 20..40 on [0, 2]; red(0.5) = 62.5 is within 0..100
        assertEquals(Set.of(), Overshoot.at(blend(Scheme.GLOBAL), 0.5));
        assertEquals(Set.of(), Overshoot.at(blend(Scheme.GLOBAL), 1), "at a keyframe nothing overshoots");
        assertEquals(Set.of(), Overshoot.at(new KeyframeBlend(List.of(), Scheme.GLOBAL), 0));
    }

    @Test
    void lessThanOneLevelPastTheRangeIsNotWorthAWord() {
        // red(1.01) = 100.495 is within VISIBLE of the keyframes' 100; red(1.03) = 101.455 is not
        assertEquals(Set.of(), Overshoot.at(blend(Scheme.GLOBAL), 1.01));
        assertEquals(Set.of(Attribute.RED), Overshoot.at(blend(Scheme.GLOBAL), 1.03));
        // below the range too: red 100, 0, 0 is 100 - 150 t + 50 t^2, -12.5 at t = 1.5
        KeyframeBlend dips = new KeyframeBlend(List.of(
                new Keyframe(0, 0, 0, 20, 100, 0, 0, 0),
                new Keyframe(1, 0, 0, 20, 0, 0, 0, 0),
                new Keyframe(2, 0, 0, 20, 0, 0, 0, 0)), Scheme.GLOBAL);
        assertEquals(Set.of(Attribute.RED), Overshoot.at(dips, 1.5));
        assertEquals(Set.of(), Overshoot.at(dips, 1.01), "red(1.01) = -0.495: within VISIBLE");
    }

    @Test
    void theWordsSayWhatAndWhy() {
        assertEquals("", Overshoot.told(false, Set.of(), Scheme.GLOBAL));
        assertEquals("colour overshoots the keyframes: a global polynomial does that; press g for local",
                Overshoot.told(false, Set.of(Attribute.GREEN), Scheme.GLOBAL));
        assertEquals("size overshoots the keyframes: a local cubic does that too, a little",
                Overshoot.told(false, Set.of(Attribute.RADIUS), Scheme.LOCAL));
        assertEquals("off the window, size and colour overshoot: a global polynomial does that; press g for local",
                Overshoot.told(true, Set.of(Attribute.RADIUS, Attribute.BLUE), Scheme.GLOBAL));
        assertEquals("the disk is off the window: a global polynomial does that; press g for local",
                Overshoot.told(true, Set.of(), Scheme.GLOBAL));
    }

    @Test
    void exactlyOneLevelPastTheRangeIsStillNotWorthAWord() {
        // red through 0, 8, 8 is 8 (3t - t^2) / 2: 9 at t = 1.5, the keyframes' 8 plus exactly VISIBLE;
        // green through 8, 0, 0 is its mirror, -1 at t = 1.5; red 10, 18, 18 and green -2 one level further
        KeyframeBlend edge = new KeyframeBlend(List.of(
                new Keyframe(0, 0, 0, 20, 0, 8, 0, 0),
                new Keyframe(1, 0, 0, 20, 8, 0, 0, 0),
                new Keyframe(2, 0, 0, 20, 8, 0, 0, 0)), Scheme.GLOBAL);
        assertEquals(9, edge.poseAt(1.5).orElseThrow().red(), "exactly, in doubles");
        assertEquals(-1, edge.poseAt(1.5).orElseThrow().green());
        assertEquals(Set.of(), Overshoot.at(edge, 1.5));
        KeyframeBlend past = new KeyframeBlend(List.of(
                new Keyframe(0, 0, 0, 20, 0, 16, 0, 0),
                new Keyframe(1, 0, 0, 20, 16, 0, 0, 0),
                new Keyframe(2, 0, 0, 20, 16, 0, 0, 0)), Scheme.GLOBAL);
        assertEquals(Set.of(Attribute.RED, Attribute.GREEN), Overshoot.at(past, 1.5), "18 and -2: two levels out");
    }
}
