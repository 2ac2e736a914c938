package lagrange.sketch;

import lagrange.curve.Clipping;
import lagrange.curve.Curves;
import lagrange.curve.Polyline;
import lagrange.curve.Scheme;
import processing.core.PGraphics;

/**
 * Strokes one of the curve mode's curves: through the vertices {@link Polyline#simplify} keeps
 * (Java2D's cost grows with the vertices it strokes, and at high levels most of them lie on a
 * straight chord to well within a pixel), clipped to the window (the global polynomial swings
 * far beyond it), and, while a point is held, with what has not moved since the press faded, so
 * that the part that moved stands out in full colour.
 */
final class CurveStroke {

    static final float WEIGHT = 3;
    /** The alpha of a curve's unmoved part while a point is held: pale, yet there. */
    static final int FADED_ALPHA = 0x48;
    /** Pixels a left-out curve point may stray from the drawn chord: invisible under the stroke. */
    private static final double TOLERANCE = 0.25;
    /** The most curve steps one drawn chord replaces, which bounds the cost of finding it. */
    private static final int MAX_RUN = 16;

    private final Scheme scheme;
    private final int colour;
    /** The curve version whose points the first {@code vertices} of {@code kept} index. */
    private int drawnVersion = -1;
    private int[] kept = new int[0];
    private int vertices;
    private final double[] clipped = new double[4];

    CurveStroke(Scheme scheme, int colour) {
        this.scheme = scheme;
        this.colour = colour;
    }

    static int faded(int colour) {
        return FADED_ALPHA << 24 | colour & 0xFFFFFF;
    }

    void draw(PGraphics g, Curves curves) {
        double[][] curve = curves.points(scheme);
        if (curves.version(scheme) != drawnVersion) {
            drawnVersion = curves.version(scheme);
            if (kept.length < curve.length) {
                kept = new int[curve.length];
            }
            vertices = Polyline.simplify(curve, curves.step(scheme), TOLERANCE, MAX_RUN, kept);
        }
        boolean comparing = curves.comparing(scheme);
        // a little beyond the window, so that no clipped end shows its cap
        double margin = WEIGHT;
        g.noFill();
        g.strokeWeight(WEIGHT);
        boolean open = false;
        boolean openMoved = false;
        for (int k = 1; k < vertices; k++) {
            double[] a = curve[kept[k - 1]];
            double[] b = curve[kept[k]];
            boolean moved = !comparing || curves.moved(scheme, kept[k - 1]) || curves.moved(scheme, kept[k]);
            boolean visible = Clipping.segment(a[0], a[1], b[0], b[1],
                    -margin, -margin, g.width + margin, g.height + margin, clipped);
            boolean continues = visible && open && moved == openMoved && clipped[0] == a[0] && clipped[1] == a[1];
            if (open && !continues) {
                g.endShape();
                open = false;
            }
            if (!visible) {
                continue;
            }
            if (!open) {
                g.stroke(moved ? colour : faded(colour));
                g.beginShape();
                g.vertex((float) clipped[0], (float) clipped[1]);
                open = true;
                openMoved = moved;
            }
            g.vertex((float) clipped[2], (float) clipped[3]);
            if (clipped[2] != b[0] || clipped[3] != b[1]) {
                g.endShape(); // it leaves the window here
                open = false;
            }
        }
        if (open) {
            g.endShape();
        }
    }
}
