package lagrange.view;

import lagrange.curve.Polyline;

/**
 * The vertices of a curve that a drawing needs ({@link Polyline#simplify}), found again only when
 * the curve changed: a frame without an edit costs only the stroke.
 */
final class DrawnVertices {

    /** Pixels a left-out curve point may stray from the drawn chord: invisible under the stroke. */
    private static final double TOLERANCE = 0.25;
    /** The most curve steps one drawn chord replaces, which bounds the cost of finding it. */
    private static final int MAX_RUN = 16;

    /** The indices into the curve of the drawn vertices: the first {@code count} of them. */
    int[] kept = new int[0];
    int count;
    private int version = -1;

    /**
     * Finds the vertices of {@code curve} again when {@code curveVersion} differs from the last;
     * a clicked point is every {@code step}-th curve point and always kept.
     */
    void update(double[][] curve, int step, int curveVersion) {
        if (curveVersion == version) {
            return;
        }
        version = curveVersion;
        if (kept.length < curve.length) {
            kept = new int[curve.length];
        }
        count = Polyline.simplify(curve, step, TOLERANCE, MAX_RUN, kept);
    }
}
