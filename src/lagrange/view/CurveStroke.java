package lagrange.view;

import lagrange.curve.Clipping;
import lagrange.curve.Curves;
import lagrange.curve.Polyline;
import lagrange.curve.Scheme;
import lagrange.window.Layout;
import lagrange.draw.Canvas;

/**
 * Strokes one of the curve mode's curves through the vertices {@link Polyline#simplify} keeps
 * (at high levels most of them lie on a straight chord to well within a pixel), clipped to the
 * drawing area between the header's bands (the global polynomial swings far beyond it). While a
 * point is held, the lecture's "local control" is shown: the curve as it was at the press stays
 * faded ({@link PressLayer} draws it once per press), and over it only what moved since is
 * stroked, in full colour, each frame.
 *
 * <p>Each chord is drawn as a line of its own with square caps, not as one polyline: Java2D
 * fills such a line as one antialiased parallelogram, where it strokes a polyline scanline by
 * scanline, three times slower on the long steep chords of the global polynomial (1.5 ms a frame
 * with 30 zigzag points). The caps of two chords overlap where a join would be: at the small
 * turns between kept vertices that looks the same, and at a sharp turn it ends within a pixel
 * or two of the vertex, where the polyline's mitred join grew a spike.
 */
public final class CurveStroke {

    public static final float WEIGHT = 3;
    /** A dash's length and its gap's, in stage units. */
    static final double DASH = 9;
    /** Curves closer than this everywhere (a tenth of a stroke) look like one. */
    static final double SAME = 0.3;
    /** How strongly a faded curve shows its colour over the white: pale, yet there. */
    static final int FADED_ALPHA = 0x50;

    private final Scheme scheme;
    private final int colour;
    private final DrawnVertices current = new DrawnVertices();
    private final DrawnVertices atPress = new DrawnVertices();
    private final double[] clipped = new double[4];

    public CurveStroke(Scheme scheme, int colour) {
        this.scheme = scheme;
        this.colour = colour;
    }

    /**
     * {@code colour} as it looks drawn with {@link #FADED_ALPHA} on white, but opaque: where the
     * curves do not cross it looks the same, and Java2D strokes an opaque colour faster.
     */
    public static int faded(int colour) {
        int opaque = 0xFF000000;
        for (int shift = 0; shift <= 16; shift += 8) {
            int channel = colour >> shift & 0xFF;
            opaque |= (channel * FADED_ALPHA + 0xFF * (0xFF - FADED_ALPHA) + 0x7F) / 0xFF << shift;
        }
        return opaque;
    }

    /** The curve in full colour; while a point is held, only the chords of it that moved since the press. */
    public void draw(Canvas g, Curves curves) {
        double[][] curve = curves.points(scheme);
        current.update(curve, curves.step(scheme), curves.version(scheme));
        stroke(g, curve, current, curves.comparing(scheme) ? curves : null, colour);
    }

    /**
     * The curve dashed, in full colour: drawn over a curve it lies on (the J-spline at s = 0 with
     * uniform t is the four-point curve itself), so that both still show. Dashes of
     * {@link #DASH} units along the curve, gaps as long.
     */
    public void drawDashed(Canvas g, Curves curves) {
        double[][] curve = curves.points(scheme);
        g.stroke(colour);
        g.strokeWeight(WEIGHT);
        g.strokeCap(Canvas.SQUARE);
        double along = 0;
        for (int k = 1; k < curve.length; k++) {
            double[] a = curve[k - 1];
            double[] b = curve[k];
            double length = Math.hypot(b[0] - a[0], b[1] - a[1]);
            double from = 0;
            while (from < length) {
                double phase = (along + from) % (2 * DASH);
                double to = Math.min(length, from + (phase < DASH ? DASH - phase : 2 * DASH - phase));
                if (phase < DASH && length > 0) {
                    g.line((float) (a[0] + (b[0] - a[0]) * from / length), (float) (a[1] + (b[1] - a[1]) * from / length),
                            (float) (a[0] + (b[0] - a[0]) * to / length), (float) (a[1] + (b[1] - a[1]) * to / length));
                }
                from = to;
            }
            along += length;
        }
        g.strokeCap(Canvas.ROUND);
    }

    /** Whether two curves lie on each other: as many points, none apart by more than {@link #SAME}. */
    public static boolean coincide(double[][] a, double[][] b) {
        if (a.length != b.length || a.length == 0) {
            return false;
        }
        for (int k = 0; k < a.length; k++) {
            if (Math.abs(a[k][0] - b[k][0]) > SAME || Math.abs(a[k][1] - b[k][1]) > SAME) {
                return false;
            }
        }
        return true;
    }

    /** The curve as it was at the held point's press, faded, whole. */
    void drawAtPress(Canvas g, Curves curves) {
        double[][] curve = curves.atPress(scheme);
        atPress.update(curve, curves.step(scheme), curves.pressVersion(scheme));
        stroke(g, curve, atPress, null, faded(colour));
    }

    /**
     * The chords between the kept vertices of {@code curve} in {@code strokeColour}; with
     * {@code moved} given, only those an end of which moved since the press.
     */
    private void stroke(Canvas g, double[][] curve, DrawnVertices drawn, Curves moved, int strokeColour) {
        // a little into the bands, so that a clipped end's cap lies under them
        double margin = WEIGHT;
        double top = Header.TOP_BAND - margin;
        double bottom = Layout.STAGE - Header.BOTTOM_BAND + margin;
        g.stroke(strokeColour);
        g.strokeWeight(WEIGHT);
        g.strokeCap(Canvas.PROJECT);
        for (int k = 1; k < drawn.count; k++) {
            double[] a = curve[drawn.kept[k - 1]];
            double[] b = curve[drawn.kept[k]];
            boolean changed = moved == null
                    || moved.moved(scheme, drawn.kept[k - 1]) || moved.moved(scheme, drawn.kept[k]);
            if (changed && Clipping.segment(a[0], a[1], b[0], b[1], -margin, top, Layout.STAGE + margin, bottom, clipped)) {
                g.line((float) clipped[0], (float) clipped[1], (float) clipped[2], (float) clipped[3]);
            }
        }
        g.strokeCap(Canvas.ROUND); // Processing's default, which the other drawings expect
    }
}
