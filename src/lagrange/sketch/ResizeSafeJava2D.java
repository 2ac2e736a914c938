package lagrange.sketch;

import processing.awt.PGraphicsJava2D;
import processing.awt.PSurfaceAWT;
import processing.core.PGraphics;
import processing.core.PSurface;

/**
 * Processing's Java2D renderer on a window that survives any burst of resizes.
 *
 * <p>Why: {@code PSurfaceAWT.render()} copies the frame to the window through one AWT
 * {@code BufferStrategy}, and Processing calls it from two threads: the animation thread after
 * each {@code draw()}, and the AWT event thread whenever the canvas is validated or painted,
 * which a resize does. A {@code BufferStrategy} is not safe for two threads: while the event
 * thread remakes the buffers for the new size, the animation thread's {@code show()} finds none,
 * throws {@code IllegalStateException: Buffers have not been created}, and the animation thread
 * ends (processing/processing4 #1146). Measured under Xvfb: 60 sizes 30 ms apart end it in two
 * runs of three; the window then keeps a stretched, stale frame and ESC no longer quits.
 *
 * <p>Here the animation thread alone puts frames on the window; the event thread's calls are
 * left out, as the next frame (a frame period later) shows the new size anyway. The sketch
 * loops, so there always is a next frame. Named in {@code size()} and {@code fullScreen()} by
 * its class name, as Processing asks of a renderer.
 */
public class ResizeSafeJava2D extends PGraphicsJava2D {

    /** Processing makes its renderer by reflection, with a public constructor of no arguments. */
    public ResizeSafeJava2D() {
        super();
    }

    @Override
    public PSurface createSurface() {
        return surface = new Surface(this);
    }

    /** Processing's own window, with its frames shown by the animation thread only. */
    static final class Surface extends PSurfaceAWT {

        Surface(PGraphics graphics) {
            super(graphics);
        }

        @Override
        protected void render() {
            if (Thread.currentThread() == thread) {
                super.render();
            }
        }
    }
}
