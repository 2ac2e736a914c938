package lagrange.animation;

import static lagrange.animation.BlendFixtures.along;
import static lagrange.animation.BlendFixtures.roundOff;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import lagrange.animation.KeyframeBlend.Scheme;
import org.junit.jupiter.api.Test;

/** The blend at its edges: overshoot, one or no keyframe, bad times, the sampled path, the schemes' names. */
class KeyframeBlendEdgesTest {

    @Test
    void overshootIsKeptInThePoseAndClampedForDrawing() {
        // radius 50, 1, 1, 50 at t = 0..3; at 1.5 the weights -1/16, 9/16, 9/16, -1/16 give -82/16
        List<Keyframe> keyframes = List.of(
                new Keyframe(0, 0, 0, 50, 255, 0, 100, 0),
                new Keyframe(1, 0, 0, 1, 0, 255, 100, 0),
                new Keyframe(2, 0, 0, 1, 0, 255, 100, 0),
                new Keyframe(3, 0, 0, 50, 255, 0, 100, 0));
        KeyframeBlend blend = new KeyframeBlend(keyframes, Scheme.GLOBAL);
        Keyframe raw = blend.poseAt(1.5).orElseThrow();
        assertEquals(-82.0 / 16, raw.radius(), roundOff(82.0 / 16));
        assertEquals(-510.0 / 16, raw.red(), roundOff(510.0 / 16));
        assertEquals(9 * 510.0 / 16, raw.green(), roundOff(9 * 510.0 / 16));
        Keyframe drawn = blend.drawablePoseAt(1.5).orElseThrow();
        assertEquals(0, drawn.radius());
        assertEquals(0, drawn.red());
        assertEquals(255, drawn.green());
        assertEquals(100, drawn.blue());
    }

    @Test
    void oneKeyframeIsEveryPose() {
        Keyframe only = new Keyframe(2, 10, 20, 30, 40, 50, 60, 1);
        KeyframeBlend blend = new KeyframeBlend(List.of(only), Scheme.LOCAL);
        assertSame(only, blend.poseAt(-7).orElseThrow());
        assertSame(only, blend.poseAt(2).orElseThrow());
        assertSame(only, blend.poseAt(9).orElseThrow());
        PathSamples path = blend.samplePath(200);
        assertEquals(1, path.size());
        assertEquals(10, path.x(0));
        assertEquals(20, path.y(0));
    }

    @Test
    void noKeyframesMeansNoPoseAndNoPath() {
        KeyframeBlend blend = new KeyframeBlend(List.of(), Scheme.GLOBAL);
        assertTrue(blend.isEmpty());
        assertTrue(blend.poseAt(1).isEmpty());
        assertTrue(blend.drawablePoseAt(1).isEmpty());
        assertEquals(0, blend.samplePath(200).size());
        assertThrows(IllegalStateException.class, () -> blend.support(1));
        assertThrows(IllegalStateException.class, () -> blend.clampTime(1));
    }

    @Test
    void refusesTimesThatAreNotStrictlyIncreasing() {
        Keyframe early = new Keyframe(1, 0, 0, 10, 0, 0, 0, 0);
        Keyframe late = early.withTime(2);
        for (List<Keyframe> bad : List.of(List.of(early, early), List.of(late, early))) {
            IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                    () -> new KeyframeBlend(bad, Scheme.GLOBAL));
            assertTrue(e.getMessage().contains("strictly increasing"), e.getMessage());
            assertTrue(e.getMessage().startsWith("keyframe 1 is at 1.0 s, not after keyframe 0 at "), e.getMessage());
        }
    }

    @Test
    void theBlendKeepsItsSchemeClampsOnlyFiniteTimesAndSamplesTwoPointsAtLeast() {
        KeyframeBlend blend = new KeyframeBlend(along(3, s -> s), Scheme.LOCAL);
        assertEquals(Scheme.LOCAL, blend.scheme());
        assertThrows(IllegalArgumentException.class, () -> blend.clampTime(Double.NaN));
        PathSamples ends = blend.samplePath(2);
        assertEquals(2, ends.size(), "two samples, the first and last keyframes");
        assertEquals(0, ends.time(0));
        assertEquals(2, ends.time(1));
    }

    @Test
    void refusesANonFiniteTime() {
        KeyframeBlend blend = new KeyframeBlend(along(3, s -> s), Scheme.GLOBAL);
        assertThrows(IllegalArgumentException.class, () -> blend.poseAt(Double.NaN));
        assertThrows(IllegalArgumentException.class, () -> new KeyframeBlend(List.of(), Scheme.GLOBAL)
                .poseAt(Double.POSITIVE_INFINITY));
    }

    @Test
    void thePathSamplesEvenTimesFromFirstToLastExactly() {
        List<Keyframe> keyframes = new ArrayList<>();
        double[] times = {0.3, 1.1, 2.0, 3.7};
        for (int i = 0; i < times.length; i++) {
            keyframes.add(new Keyframe(times[i], 100 * i + 50, 300 + 80 * Math.sin(i), 20, 0, 0, 0, 0));
        }
        KeyframeBlend blend = new KeyframeBlend(keyframes, Scheme.GLOBAL);
        PathSamples path = blend.samplePath(200);
        assertEquals(200, path.size());
        assertEquals(0.3, path.time(0));
        assertEquals(3.7, path.time(199));
        assertEquals(keyframes.get(0).x(), path.x(0));
        assertEquals(keyframes.get(3).y(), path.y(199));
        double step = (3.7 - 0.3) / 199;
        for (int i = 0; i < path.size(); i++) {
            assertEquals(0.3 + step * i, path.time(i), roundOff(3.7));
            Keyframe pose = blend.poseAt(path.time(i)).orElseThrow();
            assertEquals(pose.x(), path.x(i));
            assertEquals(pose.y(), path.y(i));
        }
        assertThrows(IllegalArgumentException.class, () -> blend.samplePath(1));
    }

    @Test
    void pathSamplesAreCopiedInAndOut() {
        double[] xs = {1, 2};
        PathSamples path = new PathSamples(new double[] {0, 1}, xs, new double[] {3, 4});
        xs[0] = 99;
        path.xs()[1] = 99;
        assertEquals(1, path.x(0));
        assertEquals(2, path.x(1));
        assertThrows(IllegalArgumentException.class,
                () -> new PathSamples(new double[] {0}, new double[] {1, 2}, new double[] {3}));
    }

    @Test
    void schemesToggleAndHaveLabels() {
        assertEquals(Scheme.LOCAL, Scheme.GLOBAL.toggled());
        assertEquals(Scheme.GLOBAL, Scheme.LOCAL.toggled());
        assertEquals("local", Scheme.LOCAL.label());
    }
}
