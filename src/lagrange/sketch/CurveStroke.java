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
 * was at the press stays faded ({@link PressLayer} draws it once per press), and over it only
 * what moved since is stroked, in full colour, each frame.
 */
final class CurveStroke {

    static final float WEIGHT = 3;
    /** How strongly a faded curve shows its colour over the white: pale, yet there. */
    static final int FADED_ALPHA = 0x50;

    private final Scheme scheme;
    private final int colour;
    private final DrawnVertices current = new DrawnVertices();
    private final DrawnVertices atPress = new DrawnVertices();
    private final double[] clipped = new double[4];

    CurveStroke(Scheme scheme, int colour) {
        this.scheme = scheme;
        this.colour = colour;
    }

    /**
     * {@code colour} as it looks drawn with {@link #FADED_ALPHA} on white, but opaque: where the
     * curves do not cross it looks the same, and Java2D strokes an opaque colour faster.
     */
    static int faded(int colour) {
        int opaque = 0xFF000000;
        for (int shift = 0; shift <= 16; shift += 8) {
            int channel = colour >> shift & 0xFF;
            opaque |= (channel * FADED_ALPHA + 0xFF * (0xFF - FADED_ALPHA) + 0x7F) / 0xFF << shift;
        }
        return opaque;
    }

    /** The curve in full colour; while a point is held, only the chords of it that moved since the press. */
    void draw(PGraphics g, Curves curves) {
        double[][] curve = curves.points(scheme);
        current.update(curve, curves.step(scheme), curves.version(scheme));
        stroke(g, curve, current, curves.comparing(scheme) ? curves : null, colour);
    }

    /** The curve as it was at the held point's press, faded, whole. */
    void drawAtPress(PGraphics g, Curves curves) {
        double[][] curve = curves.atPress(scheme);
        atPress.update(curve, curves.step(scheme), curves.pressVersion(scheme));
        stroke(g, curve, atPress, null, faded(colour));
    }

    /**
     * The kept vertices of {@code curve} in {@code strokeColour} as runs of shapes; with
     * {@code moved} given, only the chords an end of which moved since the press.
     */
    private void stroke(PGraphics g, double[][] curve, DrawnVertices drawn, Curves moved, int strokeColour) {
        // a little beyond the window, so that no clipped end shows its cap
        double margin = WEIGHT;
        g.noFill();
        g.stroke(strokeColour);
        g.strokeWeight(WEIGHT);
        boolean open = false;
        for (int k = 1; k < drawn.count; k++) {
            double[] a = curve[drawn.kept[k - 1]];
            double[] b = curve[drawn.kept[k]];
            boolean changed = moved == null
                    || moved.moved(scheme, drawn.kept[k - 1]) || moved.moved(scheme, drawn.kept[k]);
            boolean visible = changed && Clipping.segment(a[0], a[1], b[0], b[1],
                    -margin, -margin, g.width + margin, g.height + margin, clipped);
            boolean continues = visible && open && clipped[0] == a[0] && clipped[1] == a[1];
            if (open && !continues) {
                g.endShape();
                open = false;
            }
            if (!visible) {
                continue;
            }
            if (!open) {
                g.beginShape();
                g.vertex((float) clipped[0], (float) clipped[1]);
                open = true;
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
