package lagrange.animation;

import java.util.ArrayList;
import java.util.List;
import java.util.function.DoubleUnaryOperator;

/** Keyframes along closed-form polynomials, and the round-off their blends are held to. */
final class BlendFixtures {

    private BlendFixtures() {
    }

    /** Keyframes at t = 0, 1, ..., n-1 whose x is p(t), y is 2 p(t), the other attributes fixed. */
    static List<Keyframe> along(int n, DoubleUnaryOperator p) {
        List<Keyframe> keyframes = new ArrayList<>();
        for (int i = 0; i < n; i++) {
            keyframes.add(new Keyframe(i, p.applyAsDouble(i), 2 * p.applyAsDouble(i), 20, 10, 20, 30, 0));
        }
        return keyframes;
    }

    static double x(KeyframeBlend blend, double t) {
        return blend.poseAt(t).orElseThrow().x();
    }

    /** Round-off of a few operations on doubles as large as {@code scale} (the largest value blended). */
    static double roundOff(double scale) {
        return 1e-12 * Math.max(1, Math.abs(scale));
    }
}
