package lagrange.samples;

import java.util.Arrays;
import lagrange.Neville.Method;
import lagrange.mode.Area;
import lagrange.mode.Decimals;
import lagrange.mode.Grab;
import lagrange.mode.Mode;

/**
 * The lecture's first motivation, interpolating samples of a function, and its warning, that
 * the polynomial answers everywhere to every sample: f on [-1, 1], n samples of it at equispaced
 * or Chebyshev nodes, the polynomial through them by Neville's algorithm and its error. A sample
 * dragged up or down gets an offset from f (noise on one datum). The polynomial is computed
 * again only after an edit, when it is next asked for.
 */
public final class FunctionSamples implements Mode {

    public static final int MIN_NODES = 2;
    public static final int MAX_NODES = 40;
    public static final int DEFAULT_NODES = 11;
    /**
     * The most nodes the recursion draws: its 2^n - 1 calls a sample are 4,095 at 12 nodes, about
     * 3 ms for the plot's 531 columns (5.3 us a sample, four times n = 10's measured 1.3 us),
     * under a fifth of a frame after each drag; every node more doubles it (13: 6 ms, 14: 12 ms).
     */
    public static final int MAX_RECURSIVE_NODES = 12;
    /** How near, in pixels, a press must be to a sample to take it. */
    static final double GRAB_RADIUS = 14;

    private final SamplesFrame frame;
    private final double[] xs;
    private SampledFunction function = SampledFunction.RUNGE;
    private NodeSet nodeSet = NodeSet.EQUISPACED;
    private int n = DEFAULT_NODES;
    private Method method = Method.ITERATIVE;
    private final double[] offsets = new double[MAX_NODES];
    private final Grab grab = new Grab();
    private String notice = "";
    /** The nodes and their Lebesgue constant, kept while n and the node set stay. */
    private double[] nodes;
    private double lebesgue;
    private SampledPolynomial polynomial;

    /** The mode drawn in {@code area} of the stage (see {@link SamplesFrame}). */
    public FunctionSamples(Area area) {
        frame = new SamplesFrame(area);
        xs = new double[frame.columns()];
        Arrays.setAll(xs, frame::x);
    }

    @Override
    public String name() {
        return "function samples";
    }

    @Override
    public String help() {
        return "f: function   c: equispaced / Chebyshev nodes   , / .: fewer / more nodes (2 to 40)\n"
                + "drag a sample up or down: noise on one datum   r / i: recursive / iterative";
    }

    @Override
    public void press(double x, double y) {
        notice = "";
        SampledPolynomial p = polynomial();
        int nearest = -1;
        double best = GRAB_RADIUS;
        for (int i = 0; i < n; i++) {
            double d = Math.hypot(x - frame.pixelX(p.node(i)), y - frame.pixelY(function, p.datum(i)));
            if (d <= best) {
                best = d;
                nearest = i;
            }
        }
        if (nearest >= 0) {
            grab.take(nearest, x, y, frame.pixelX(p.node(nearest)), frame.pixelY(function, p.datum(nearest)));
        }
    }

    @Override
    public void drag(double x, double y) {
        if (grab.isHeld()) {
            int i = grab.index();
            double node = polynomial().node(i);
            offsets[i] = frame.valueAt(function, frame.clampY(grab.y(y))) - function.at(node);
            polynomial = null;
        }
    }

    @Override
    public void release() {
        grab.end();
    }

    @Override
    public void key(char key, double mouseX, double mouseY) {
        notice = SamplesKeys.type(this, key);
    }

    void use(Method method) {
        this.method = method;
        polynomial = null;
    }

    /** New samples: the offsets go with the old ones, and so does a drag. */
    void resampled(SampledFunction f, NodeSet set, int count) {
        boolean moved = set != nodeSet || count != n;
        function = f;
        nodeSet = set;
        n = count;
        Arrays.fill(offsets, 0);
        grab.end();
        if (moved) {
            nodes = null;
        }
        polynomial = null;
    }

    /**
     * Opens a saved state by the mode's rules: 2 to 40 nodes, the recursion within its limit,
     * one offset per node (or none) that keeps its sample inside the plot. Returns "" or what
     * was refused; a refused state changes nothing.
     */
    public String restore(SamplesState state) {
        String refused = state.refusal();
        if (!refused.isEmpty()) {
            return refused;
        }
        resampled(state.function(), state.nodes(), state.n());
        method = state.method();
        for (int i = 0; i < state.offsets().size(); i++) {
            offsets[i] = state.offsets().get(i);
        }
        notice = "";
        return "";
    }

    /** The polynomial of the samples as they are now, computed again only after an edit. */
    public SampledPolynomial polynomial() {
        if (nodes == null) {
            nodes = nodeSet.nodes(n, SampledFunction.A, SampledFunction.B);
            lebesgue = SampledPolynomial.lebesgue(nodes, xs);
        }
        if (polynomial == null) {
            polynomial = new SampledPolynomial(function, nodes, offsets, xs, method, lebesgue);
        }
        return polynomial;
    }

    /** "Runge, 11 equispaced nodes: max error 1.92, Lebesgue 29.9". */
    public String status() {
        SampledPolynomial p = polynomial();
        return function.title() + ", " + n + " " + nodeSet.title() + " nodes: max error " + figure(p.maxError())
                + ", Lebesgue " + figure(p.lebesgue());
    }

    /**
     * Three significant digits, with an exponent below 0.001 and from 100,000: "1.92", "0.0150",
     * "29.9", "1235", "2.49e-7", "3.10e5"; values are errors and sums of magnitudes, never negative.
     */
    public static String figure(double value) {
        if (value != 0 && (value < 1e-3 || value >= 1e5)) {
            return Decimals.scientific(value, 2).replace("e+0", "e").replace("e-0", "e-").replace("e+", "e");
        }
        return value >= 100 ? Decimals.fixed(value, 0) : Decimals.general(value, 3);
    }

    @Override
    public String message() {
        return notice;
    }

    public SamplesFrame frame() {
        return frame;
    }

    /** The x of every plotted column, left to right; the array is the mode's own. */
    public double[] columns() {
        return xs;
    }

    public SampledFunction function() {
        return function;
    }

    public NodeSet nodeSet() {
        return nodeSet;
    }

    public int n() {
        return n;
    }

    public Method method() {
        return method;
    }

    /** Sample i's offset from f, in f's units. */
    public double offset(int i) {
        if (i < 0 || i >= n) {
            throw new IllegalArgumentException("no sample " + i + " of " + n);
        }
        return offsets[i];
    }

    /** How many samples are off f, dragged. */
    public int dragged() {
        int dragged = 0;
        for (int i = 0; i < n; i++) {
            dragged += offsets[i] != 0 ? 1 : 0;
        }
        return dragged;
    }

    /** Whether some sample is off f. */
    public boolean hasOffsets() {
        return dragged() > 0;
    }

    /** The sample a held button drags, or -1. */
    public int held() {
        return grab.index();
    }
}
