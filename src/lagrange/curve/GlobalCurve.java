package lagrange.curve;

import java.util.List;
import lagrange.Neville;
import lagrange.mode.Area;

/**
 * The lecture's first curve, P(t) = (x(t), y(t)), x and y each the polynomial by {@link Neville}
 * through all the clicked points, with chordal t (t_0 = 0, each step the edge's length). It
 * swings ever wider with more points: the lack of local control the lecture warns of.
 *
 * <p>Sampled at {@link #samplesPerEdge} equal steps of t in every edge, so that sample k of a
 * drag's frame and of the press are at the same place along the edge. The sample arrays are
 * reused while the number of points stays, so a drag allocates nothing per sample.
 */
final class GlobalCurve {

    /** About this many samples in all: as many as the window has pixel columns, smooth enough. */
    static final int SAMPLES = 600;
    /** Even with many edges each gets a few samples, so that its arc is not a chord. */
    static final int MIN_SAMPLES_PER_EDGE = 8;
    /**
     * The most points the global polynomial goes through. It costs O(n^2) a sample for at least
     * 8 samples an edge, O(n^3) in all: milliseconds at 100 points, minutes at the 1,000 a file
     * may hold (found by SnapshotFuzzTest's seed of 1,000 points), each frame a point moves; and
     * long before that it swings out of any window. The curve mode keeps to it (SubdivisionCurve).
     */
    static final int MOST_POINTS = 100;
    /** Why the global polynomial is not shown with more points. */
    static final String TOO_MANY = "the global polynomial goes through at most " + MOST_POINTS
            + " points: g hides it, then add more";

    private double[] ts = new double[0];
    private double[] xs = new double[0];
    private double[] ys = new double[0];
    private double[] at = new double[0];
    private double[] sampledX = new double[0];
    private double[] sampledY = new double[0];
    private double[][] samples = new double[0][];
    private int samplesPerEdge = 1;
    private boolean leaves;

    /**
     * Samples the polynomial curve through {@code points} (each x, y), consecutive equal points
     * taken once: their t would be equal, and Neville needs distinct nodes. Cost O(n^2) per
     * sample for n distinct points.
     */
    void compute(List<double[]> points, Area area) {
        int distinct = distinctCount(points);
        resize(distinct);
        int k = 0;
        for (int i = 0; i < points.size(); i++) {
            double[] p = points.get(i);
            if (k > 0 && p[0] == xs[k - 1] && p[1] == ys[k - 1]) {
                continue;
            }
            ts[k] = k == 0 ? 0 : ts[k - 1] + Math.hypot(p[0] - xs[k - 1], p[1] - ys[k - 1]);
            xs[k] = p[0];
            ys[k] = p[1];
            k++;
        }
        // every sample but the last lies in an edge, at an equal step of its t-interval
        for (int s = 0; s + 1 < at.length; s++) {
            int edge = s / samplesPerEdge;
            at[s] = ts[edge] + (ts[edge + 1] - ts[edge]) * (s % samplesPerEdge) / samplesPerEdge;
        }
        if (distinct > 0) {
            at[at.length - 1] = ts[distinct - 1];
            Neville.sample(Neville.Method.ITERATIVE, ts, xs, at, sampledX);
            Neville.sample(Neville.Method.ITERATIVE, ts, ys, at, sampledY);
        }
        leaves = false;
        for (int s = 0; s < samples.length; s++) {
            samples[s][0] = sampledX[s];
            samples[s][1] = sampledY[s];
            leaves |= !area.contains(sampledX[s], sampledY[s], 0);
        }
    }

    private static int distinctCount(List<double[]> points) {
        int distinct = 0;
        for (int i = 0; i < points.size(); i++) {
            double[] p = points.get(i);
            if (i == 0 || p[0] != points.get(i - 1)[0] || p[1] != points.get(i - 1)[1]) {
                distinct++;
            }
        }
        return distinct;
    }

    /** New arrays only when the number of distinct points changed. */
    private void resize(int distinct) {
        if (ts.length == distinct) {
            return;
        }
        ts = new double[distinct];
        xs = new double[distinct];
        ys = new double[distinct];
        samplesPerEdge = distinct < 2 ? 1 : Math.max(MIN_SAMPLES_PER_EDGE, SAMPLES / (distinct - 1));
        // one sample per step of every edge and one at the end; no points give -1 * 1 + 1 = 0
        int count = (distinct - 1) * samplesPerEdge + 1;
        at = new double[count];
        sampledX = new double[count];
        sampledY = new double[count];
        samples = new double[count][2];
    }

    /** The samples, in order of t; the array is reused by the next {@link #compute}: read it, do not keep it. */
    double[][] samples() {
        return samples;
    }

    /** How many samples each edge gets; sample {@code i * samplesPerEdge()} is distinct point i. */
    int samplesPerEdge() {
        return samplesPerEdge;
    }

    /** Whether a sample lies outside the area of the last {@link #compute}. */
    boolean leaves() {
        return leaves;
    }
}
