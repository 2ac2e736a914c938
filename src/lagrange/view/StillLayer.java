package lagrange.view;

import java.util.Arrays;
import java.util.function.Consumer;
import lagrange.draw.Canvas;

/**
 * What stays still in a rectangle of the frame while the rest moves (the header and the
 * pyramid's grey runs away from a held point; the pyramid panel's tinted cells), drawn once into
 * the surface's {@link Canvas.Layer} at its resolution and copied each frame as a blit, as the curve mode's
 * {@link PressLayer} does for its press-time curves. It is drawn again whenever its key, which
 * holds every input the still part is drawn from, differs from the one it was drawn for, or the
 * rectangle lies elsewhere on the window: so it never shows anything stale.
 */
public final class StillLayer {

    /** A view whose drawing parts into what a drag leaves alone and what it moves. */
    public interface Parts {

        /**
         * Everything {@link #drawStill} reads, as numbers, strings and arrays (the layer keeps
         * its own copy of each array), or null when nothing is still now: then the view is drawn
         * whole, by {@link View#draw}.
         */
        Object[] stillKey();

        /** What the key says, in stage units, on the frame's white ground. */
        void drawStill(Canvas g);

        /** The rest, over it: the still and the moving part together are {@link View#draw}. */
        void drawMoving(Canvas g);
    }

    /** The surface the layer was made by, and its layer; another surface makes its own. */
    private Canvas surface;
    private Canvas.Layer layer = Canvas.Layer.NONE;
    private Object[] shownKey;

    /**
     * Copies onto g the rectangle from (x, y), {@code width} by {@code height} in g's current
     * units, as {@code still} draws it (in those units and g's transform, on the frame's white
     * ground), drawing it again first when {@code key} (compared element by element, arrays by
     * content) or its place on the surface changed. Returns false, and draws nothing, where a
     * copy could not be the same pixels as drawing (see {@link Canvas.Layer#copy}).
     */
    public boolean draw(Canvas g, float x, float y, float width, float height, Object[] key, Consumer<Canvas> still) {
        if (g != surface) {
            surface = g;
            layer = g.newLayer();
            shownKey = null;
        }
        boolean stale = shownKey == null || !Arrays.deepEquals(key, shownKey);
        if (!layer.copy(g, x, y, width, height, stale, still)) {
            return false;
        }
        if (stale) {
            shownKey = copy(key);
        }
        return true;
    }

    /** The key as it is now: arrays copied, since the models refill theirs in place. */
    private static Object[] copy(Object[] key) {
        Object[] copy = key.clone();
        for (int k = 0; k < copy.length; k++) {
            if (copy[k] instanceof double[] values) {
                copy[k] = values.clone();
            } else if (copy[k] instanceof int[] values) {
                copy[k] = values.clone();
            } else if (copy[k] instanceof Object[] nested) {
                copy[k] = copy(nested);
            }
        }
        return copy;
    }
}
