package lagrange.sketch;

import lagrange.curve.Clipping;
import lagrange.curve.Curves;
import lagrange.curve.Polyline;
import lagrange.curve.Scheme;
import processing.core.PGraphics;

/**
 * Strokes one of the curve mode's curves through the vertices {@link Polyline#simplify} keeps
 * (Java2D's cost grows with the vertices it strokes, and at high levels most of them lie on a
 * straight chord to well within a pixel), clipped to the window (the global polynomial swings
 * far beyond it). While a point is held, the lecture's "local control" is shown: the curve as it
 * was at the press stays as a thin pale ghost, what has not moved since is faded, and what moved
 * is in full colour.
 */
final class CurveStroke {

    static final float WEIGHT = 3;
    static final float GHOST_WEIGHT = 1.5f;
    /** The alpha of a curve's unmoved part and of its ghost while a point is held: pale, yet there. */
    static final int FADED_ALPHA = 0x50;

    private final Scheme scheme;
    private final int colour;
    private final DrawnVertices current = new DrawnVertices();
    private final DrawnVertices ghost = new DrawnVertices();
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
        int step = curves.step(scheme);
        current.update(curve, step, curves.version(scheme));
        boolean comparing = curves.comparing(scheme);
        if (comparing) {
            double[][] atPress = curves.atPress(scheme);
            ghost.update(atPress, step, curves.pressVersion(scheme));
            g.strokeWeight(GHOST_WEIGHT);
            stroke(g, atPress, ghost, curves);
        }
        g.strokeWeight(WEIGHT);
        stroke(g, curve, current, comparing ? curves : null);
    }

    /**
     * The kept vertices of {@code curve} as runs of shapes; with {@code moved} given, each chord
     * in full colour if an end of it moved since the press, else faded; without, all in full
     * colour. Of the ghost only the chords that moved are drawn, faded: elsewhere the faded
     * curve lies on it.
     */
    private void stroke(PGraphics g, double[][] curve, DrawnVertices drawn, Curves moved) {
        boolean ghostly = drawn == ghost;
        // a little beyond the window, so that no clipped end shows its cap
        double margin = WEIGHT;
        g.noFill();
        boolean open = false;
        boolean openFull = false;
        for (int k = 1; k < drawn.count; k++) {
            double[] a = curve[drawn.kept[k - 1]];
            double[] b = curve[drawn.kept[k]];
            boolean changed = moved == null
                    || moved.moved(scheme, drawn.kept[k - 1]) || moved.moved(scheme, drawn.kept[k]);
            boolean full = changed && !ghostly;
            boolean visible = (changed || !ghostly) && Clipping.segment(a[0], a[1], b[0], b[1],
                    -margin, -margin, g.width + margin, g.height + margin, clipped);
            boolean continues = visible && open && full == openFull && clipped[0] == a[0] && clipped[1] == a[1];
            if (open && !continues) {
                g.endShape();
                open = false;
            }
            if (!visible) {
                continue;
            }
            if (!open) {
                g.stroke(full ? colour : faded(colour));
                g.beginShape();
                g.vertex((float) clipped[0], (float) clipped[1]);
                open = true;
                openFull = full;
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
