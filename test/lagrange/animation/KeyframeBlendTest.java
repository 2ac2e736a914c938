package lagrange.animation;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.function.DoubleUnaryOperator;
import lagrange.Neville;
import lagrange.animation.KeyframeBlend.Scheme;
import lagrange.animation.KeyframeBlend.Span;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.junit.jupiter.params.provider.EnumSource;

class KeyframeBlendTest {

    /** Keyframes at t = 0, 1, ..., n-1 whose x is p(t), y is 2 p(t), the other attributes fixed. */
    private static List<Keyframe> along(int n, DoubleUnaryOperator p) {
        List<Keyframe> keyframes = new ArrayList<>();
        for (int i = 0; i < n; i++) {
            keyframes.add(new Keyframe(i, p.applyAsDouble(i), 2 * p.applyAsDouble(i), 20, 10, 20, 30, 0));
        }
        return keyframes;
    }

    private static double x(KeyframeBlend blend, double t) {
        return blend.poseAt(t).orElseThrow().x();
    }

    /** Round-off of a few operations on doubles as large as {@code scale} (the largest value blended). */
    private static double roundOff(double scale) {
        return 1e-12 * Math.max(1, Math.abs(scale));
    }

    @ParameterizedTest
    @CsvSource({
        // p(t) = 2t^2 + 5t - 3 through keyframes at t = 0, 1, 2
        "0.5, 0",
        "1.5, 9",
        "0.25, -1.625",
    })
    void threeKeyframesReproduceAQuadraticBetweenThem(double t, double expected) {
        KeyframeBlend blend = new KeyframeBlend(along(3, s -> 2 * s * s + 5 * s - 3), Scheme.GLOBAL);
        Keyframe pose = blend.poseAt(t).orElseThrow();
        assertEquals(expected, pose.x(), roundOff(15));
        assertEquals(2 * expected, pose.y(), roundOff(30));
        assertEquals(20, pose.radius(), 0, "an attribute equal at every keyframe stays exactly so");
        assertEquals(t, pose.time());
    }

    @ParameterizedTest
    @EnumSource(Scheme.class)
    void bothSchemesReproduceAQuadraticEverywhere(Scheme scheme) {
        // p(t) = 3t^2 - 7t + 1: the quadratics of the end intervals and every cubic are p itself
        KeyframeBlend blend = new KeyframeBlend(along(6, s -> 3 * s * s - 7 * s + 1), scheme);
        for (int eighths = 0; eighths <= 40; eighths++) {
            double t = eighths / 8.0;
            double expected = 3 * t * t - 7 * t + 1;
            assertEquals(expected, x(blend, t), roundOff(41), "t = " + t);
        }
    }

    @ParameterizedTest
    @EnumSource(Scheme.class)
    void bothSchemesReproduceACubicAwayFromTheEndIntervals(Scheme scheme) {
        // p(t) = t^3 - 2t: on [1, 4] LOCAL blends cubics through 4 of its samples, which are p itself
        KeyframeBlend blend = new KeyframeBlend(along(6, s -> s * s * s - 2 * s), scheme);
        for (int eighths = 8; eighths <= 32; eighths++) {
            double t = eighths / 8.0;
            double expected = t * t * t - 2 * t;
            assertEquals(expected, x(blend, t), roundOff(115), "t = " + t);
        }
    }

    @Test
    void onTheEndIntervalsLocalIsTheQuadraticThroughThreeKeyframes() {
        // p(t) = t^3 - 2t at t = 0, 1, 2 is 0, -1, 4; at 0.5 the weights 3/8, 3/4, -1/8 give -5/4
        KeyframeBlend local = new KeyframeBlend(along(6, s -> s * s * s - 2 * s), Scheme.LOCAL);
        assertEquals(-5.0 / 4, x(local, 0.5), roundOff(4));
        KeyframeBlend global = new KeyframeBlend(along(6, s -> s * s * s - 2 * s), Scheme.GLOBAL);
        assertEquals(0.125 - 1, x(global, 0.5), roundOff(115));
    }

    @ParameterizedTest
    @CsvSource({
        // p(t) = t^5 at t = 0..5; GLOBAL reproduces it
        "GLOBAL, 2.5, 97.65625",
        "GLOBAL, 0.5, 0.03125",
        // LOCAL at 2.5: the cubic through t = 1..4, weights -1/16, 9/16, 9/16, -1/16 on 1, 32, 243, 1024
        "LOCAL, 2.5, 90.625",
        // LOCAL at 0.5: the quadratic through t = 0, 1, 2, weights 3/8, 3/4, -1/8 on 0, 1, 32
        "LOCAL, 0.5, -3.25",
        // LOCAL at 4.5: the quadratic through t = 3, 4, 5, weights -1/8, 3/4, 3/8 on 243, 1024, 3125
        "LOCAL, 4.5, 1909.5",
    })
    void aQuinticTellsTheSchemesApart(Scheme scheme, double t, double expected) {
        KeyframeBlend blend = new KeyframeBlend(along(6, s -> Math.pow(s, 5)), scheme);
        assertEquals(expected, x(blend, t), roundOff(3125));
    }

    @ParameterizedTest
    @CsvSource({
        // 6 keyframes at t = 0..5; LOCAL: the bracketing interval and one keyframe on each side
        "LOCAL, 6, 0.5, 0, 2",
        "LOCAL, 6, 1.5, 0, 3",
        "LOCAL, 6, 2.5, 1, 4",
        "LOCAL, 6, 3.5, 2, 5",
        "LOCAL, 6, 4.5, 3, 5",
        "LOCAL, 6, 2,   1, 4",
        "LOCAL, 6, 5,   3, 5",
        "LOCAL, 6, -1,  0, 2",
        "LOCAL, 6, 99,  3, 5",
        // fewer than 4 keyframes: all of them
        "LOCAL, 3, 0.5, 0, 2",
        "LOCAL, 3, 1.5, 0, 2",
        "LOCAL, 2, 0.5, 0, 1",
        "LOCAL, 1, 0,   0, 0",
        "GLOBAL, 6, 2.5, 0, 5",
        "GLOBAL, 1, 3,   0, 0",
    })
    void supportIsTheKeyframesAPoseDependsOn(Scheme scheme, int n, double t, int first, int last) {
        assertEquals(new Span(first, last), new KeyframeBlend(along(n, s -> s), scheme).support(t));
    }

    @Test
    void localPosesEqualNevilleOverTheirSupport() {
        double[] xs = {50, 400, 120, 580, 300, 60, 500};
        List<Keyframe> keyframes = new ArrayList<>();
        for (int i = 0; i < xs.length; i++) {
            keyframes.add(new Keyframe(0.7 * i * i, xs[i], 600 - xs[i], 20 + i, 10 * i, 255 - 10 * i, 100, i));
        }
        KeyframeBlend local = new KeyframeBlend(keyframes, Scheme.LOCAL);
        for (double t = 0; t <= 0.7 * 36; t += 0.05) {
            Span span = local.support(t);
            double[] ts = new double[span.size()];
            double[] values = new double[span.size()];
            for (int i = 0; i < ts.length; i++) {
                ts[i] = keyframes.get(span.first() + i).time();
                values[i] = keyframes.get(span.first() + i).x();
            }
            double expected = Neville.iterative(ts, values, t);
            assertEquals(expected, x(local, t), roundOff(expected), "t = " + t);
            assertTrue(span.size() == 4 || span.first() == 0 || span.last() == xs.length - 1);
        }
    }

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

    @ParameterizedTest
    @EnumSource(Scheme.class)
    void timesOutsideTheKeyframesAreClampedToTheEnds(Scheme scheme) {
        List<Keyframe> keyframes = along(4, s -> s * s);
        KeyframeBlend blend = new KeyframeBlend(keyframes, scheme);
        assertSame(keyframes.get(0), blend.poseAt(-2.5).orElseThrow());
        assertSame(keyframes.get(3), blend.poseAt(40).orElseThrow());
        assertEquals(0, blend.clampTime(-2.5));
        assertEquals(3, blend.clampTime(40));
        assertEquals(1.25, blend.clampTime(1.25));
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
        }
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
