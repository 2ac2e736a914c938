package lagrange.view;

import java.util.Map;
import java.util.function.Consumer;
import lagrange.curve.Curves;
import lagrange.curve.Scheme;
import lagrange.window.Layout;
import lagrange.draw.Canvas;

/**
 * The curves as they were when the held point was pressed, faded, and what stays still while it
 * is held (the control polygon's edges away from it), kept in a {@link StillLayer} of the stage
 * drawn once per press: stroking long antialiased lines is what a frame of the curve mode costs,
 * and while a point is dragged the subdivision curves move only near it, so that each frame
 * strokes only what moved. The layer is drawn first, under everything.
 */
public final class PressLayer {

    private final StillLayer layer = new StillLayer();

    /**
     * Draws, back to front in {@code order}, the press-time curve of each scheme whose moved
     * parts are being compared, and over them what {@code still} draws, which must not change
     * while the point is held; the layer is drawn again only after another press, another set
     * of compared schemes or another placement on the window (where a layer cannot be copied
     * as the same pixels, at a screen density other than 1, the same is drawn directly).
     * Returns whether it drew anything: false while no point is held.
     */
    public boolean draw(Canvas g, Curves curves, Scheme[] order, Map<Scheme, CurveStroke> strokes,
            Consumer<Canvas> still) {
        int[] presses = new int[Scheme.values().length];
        boolean any = false;
        for (Scheme scheme : order) {
            boolean comparing = curves.comparing(scheme);
            presses[scheme.ordinal()] = comparing ? curves.pressVersion(scheme) : -1;
            any |= comparing;
        }
        if (!any) {
            return false;
        }
        Consumer<Canvas> atPress = target -> {
            for (Scheme scheme : order) {
                if (presses[scheme.ordinal()] >= 0) {
                    strokes.get(scheme).drawAtPress(target, curves);
                }
            }
            still.accept(target);
        };
        if (!layer.draw(g, 0, 0, Layout.STAGE, Layout.STAGE, new Object[] {presses}, atPress)) {
            atPress.accept(g);
        }
        return true;
    }
}
