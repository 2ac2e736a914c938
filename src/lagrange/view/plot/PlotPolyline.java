package lagrange.view.plot;

import lagrange.draw.Canvas;
import lagrange.window.Layout;

/**
 * A curve sampled at every pixel column, drawn as the fewest chords that look the same: Part A's
 * polynomial, the pyramid's curves and the key idea's.
 */
final class PlotPolyline {

    /** Pixels a left-out sample may stray from the drawn chord: invisible under a stroke. */
    private static final double TOLERANCE = 0.25;
    /** The most columns one drawn chord replaces, which bounds the cost of finding it. */
    private static final int MAX_RUN = 32;

    private PlotPolyline() {
    }

    /**
     * The samples at columns 0, 1, 2, ... as an open polyline; stroke and weight must be set.
     * Java2D's cost grows with the vertices it strokes, and most columns of a smooth curve lie
     * on a straight chord to well within a pixel: a vertex is kept only where the samples left
     * out would stray more than {@link #TOLERANCE} from the chord drawn instead (the way
     * {@code Polyline.simplify} thins Part B's curve), found as it is drawn, with nothing allocated.
     * Each chord is a line of its own with square caps, as {@link CurveStroke} draws Part B's
     * curves: Java2D fills it as one antialiased parallelogram, faster than it strokes a
     * polyline, most of all on the steep chords of a polynomial that swings off the plot.
     */
    static void draw(Canvas g, double[] samples) {
        g.strokeCap(Canvas.PROJECT);
        int last = samples.length - 1;
        int anchor = 0;
        for (int k = 2; k <= last; k++) {
            if (k - anchor > MAX_RUN || strays(samples, anchor, k, Layout.STAGE)) {
                g.line(anchor, onCanvas(samples[anchor], Layout.STAGE), k - 1, onCanvas(samples[k - 1], Layout.STAGE));
                anchor = k - 1;
            }
        }
        g.line(anchor, onCanvas(samples[anchor], Layout.STAGE), last, onCanvas(samples[last], Layout.STAGE));
        g.strokeCap(Canvas.ROUND);
    }

    /** Whether a sample strictly between columns a and b lies farther than TOLERANCE from the chord a-b. */
    private static boolean strays(double[] samples, int a, int b, int height) {
        double ya = onCanvas(samples[a], height);
        double slope = (onCanvas(samples[b], height) - ya) / (b - a);
        double across = Math.sqrt(1 + slope * slope);
        for (int x = a + 1; x < b; x++) {
            if (Math.abs(onCanvas(samples[x], height) - ya - slope * (x - a)) > TOLERANCE * across) {
                return true;
            }
        }
        return false;
    }

    /**
     * Samples are one column apart, so a sample far above or below the window only decides that
     * its segment leaves the window within one column: pulling it to a height's distance keeps
     * the drawing the same and spares Java2D coordinates it rasterises slowly.
     */
    static float onCanvas(double y, int height) {
        return (float) Math.max(-height, Math.min(y, 2.0 * height));
    }
}
