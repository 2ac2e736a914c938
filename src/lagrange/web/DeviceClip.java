package lagrange.web;

import org.teavm.jso.canvas.CanvasRenderingContext2D;

/**
 * The canvas's clip, a rectangle in device pixels (the views clip only to rectangles of their
 * units, which a uniform scale keeps rectangles), as Processing's clip: a new one replaces the
 * last. The context can only narrow a clip, so it saves before clipping and restores to end it:
 * its one save, which is why the transform is kept apart ({@link UnitTransform}).
 */
final class DeviceClip {

    private final ContextState state;
    /** Left, top, width, height in device pixels, or null for none. */
    private double[] rectangle;

    DeviceClip(ContextState state) {
        this.state = state;
    }

    /** Clips to the rectangle (left, top, width, height) in device pixels, in place of any clip before. */
    void set(double[] device) {
        clear();
        CanvasRenderingContext2D context = state.context();
        context.save();
        state.transform(1, 0, 0);
        context.beginPath();
        context.rect(device[0], device[1], device[2], device[3]);
        context.clip();
        rectangle = device;
    }

    void clear() {
        if (rectangle != null) {
            state.context().restore();
            state.forget(); // the restore brought back every property as it was at the save
            rectangle = null;
        }
    }

    /** Runs {@code unclipped} with no clip, then clips again as before: what fills the whole surface. */
    void without(Runnable unclipped) {
        double[] kept = rectangle;
        clear();
        unclipped.run();
        if (kept != null) {
            set(kept);
        }
    }
}
