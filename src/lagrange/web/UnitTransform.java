package lagrange.web;

import java.util.ArrayDeque;
import java.util.Deque;

/**
 * Where the canvas's units lie on its surface: unit (x, y) at (dx + scale x, dy + scale y)
 * logical pixels, the only transforms the views make (translate, then scale uniformly), with
 * Processing's pushMatrix / popMatrix. Kept apart from the context's save / restore, which would
 * also end a clip that Processing's popMatrix leaves alone.
 */
final class UnitTransform {

    private float scale = 1;
    private float dx;
    private float dy;
    private final Deque<float[]> saved = new ArrayDeque<>();

    /** The identity, with nothing saved: how a frame starts. */
    void reset() {
        saved.clear();
        set(new float[] {1, 0, 0});
    }

    void push() {
        saved.push(get());
    }

    void pop() {
        set(saved.pop());
    }

    void translate(float x, float y) {
        dx += scale * x;
        dy += scale * y;
    }

    void scale(float factor) {
        scale *= factor;
    }

    float scale() {
        return scale;
    }

    /** Logical pixel x of unit x. */
    double x(float x) {
        return dx + scale * x;
    }

    double y(float y) {
        return dy + scale * y;
    }

    /** The transform as it is now: scale, dx, dy. */
    float[] get() {
        return new float[] {scale, dx, dy};
    }

    void set(float[] transform) {
        scale = transform[0];
        dx = transform[1];
        dy = transform[2];
    }
}
