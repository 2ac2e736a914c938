package lagrange.animation;

import static lagrange.animation.BlendFixtures.along;
import static lagrange.animation.BlendFixtures.roundOff;
import static lagrange.animation.BlendFixtures.x;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import lagrange.Neville;
import lagrange.animation.KeyframeBlend.Scheme;
import lagrange.animation.KeyframeBlend.Span;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.junit.jupiter.params.provider.EnumSource;

/** The blend against closed forms: polynomials reproduced, the schemes' supports, the local cubic. */
class KeyframeBlendTest {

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
}
