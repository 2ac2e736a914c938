package lagrange;

/** The checks of the core's input, in one place, each message naming the problem and index; the models check their own numbers with {@link #requireFinite(double, String)}. */
public final class Validation {

    private Validation() {
    }

    /** Nodes must be given, non-empty, finite and pairwise distinct. O(n^2). */
    static void requireNodes(double[] ts) {
        if (ts == null) {
            throw new IllegalArgumentException("ts (the nodes) is null");
        }
        if (ts.length == 0) {
            throw new IllegalArgumentException("ts (the nodes) is empty: at least one constraint is needed");
        }
        requireFinite(ts, "ts");
        for (int i = 0; i < ts.length; i++) {
            for (int k = 0; k < i; k++) {
                if (ts[k] == ts[i]) {
                    throw new IllegalArgumentException("ts[" + k + "] and ts[" + i + "] are equal ("
                            + ts[i] + "): the nodes must be distinct");
                }
            }
        }
    }

    /** Nodes as in {@link #requireNodes(double[])}, and one finite value per node. */
    static void requireNodes(double[] ts, double[] ps) {
        requireNodes(ts);
        if (ps == null) {
            throw new IllegalArgumentException("ps (the values) is null");
        }
        if (ps.length != ts.length) {
            throw new IllegalArgumentException("ts has " + ts.length + " nodes but ps has "
                    + ps.length + " values: they must be of the same length");
        }
        requireFinite(ps, "ps");
    }

    static void requireMethod(Neville.Method method) {
        if (method == null) {
            throw new IllegalArgumentException("method is null: choose Method.RECURSIVE or Method.ITERATIVE");
        }
    }

    /** The recursion's 2^n - 1 calls stay within {@link Neville#MAX_RECURSIVE_NODES} nodes. */
    static void requireRecursiveSize(int n) {
        if (n > Neville.MAX_RECURSIVE_NODES) {
            throw new IllegalArgumentException("the recursive method would make 2^" + n + " - 1 calls for "
                    + n + " nodes; it takes at most MAX_RECURSIVE_NODES = " + Neville.MAX_RECURSIVE_NODES
                    + ": use iterative, O(n^2), for the same value");
        }
    }

    /**
     * Parameters {@code at}, finite, and a separate {@code out} with a place for each: out may
     * be at itself (each parameter is read before its sample is written) but not ts or ps, which
     * would be overwritten while still in use.
     */
    static void requireSamples(double[] at, double[] out, double[] ts, double[] ps) {
        if (at == null || out == null) {
            throw new IllegalArgumentException((at == null ? "at" : "out") + " is null");
        }
        requireFinite(at, "at");
        if (out.length < at.length) {
            throw new IllegalArgumentException(
                    "out has " + out.length + " places for " + at.length + " samples");
        }
        if (out == ts || out == ps) {
            throw new IllegalArgumentException("out is the same array as " + (out == ts ? "ts" : "ps")
                    + ": writing the samples would change the constraints while they are in use");
        }
    }

    /**
     * Every element finite, the message naming the first that is not, e.g. "at[3]". The name is
     * put together only then: a plot checks 600 parameters, and builds no string for them.
     */
    static void requireFinite(double[] xs, String name) {
        for (int i = 0; i < xs.length; i++) {
            if (!Double.isFinite(xs[i])) {
                requireFinite(xs[i], name + "[" + i + "]");
            }
        }
    }

    /** The exception saying that the named value at t is too large for a double. */
    static IllegalArgumentException overflow(String name, double t) {
        return new IllegalArgumentException(name + " at t = " + t
                + " overflows the double range: its magnitude exceeds Double.MAX_VALUE ("
                + Double.MAX_VALUE + ")");
    }

    public static void requireFinite(double x, String name) {
        if (!Double.isFinite(x)) {
            throw new IllegalArgumentException(name + " is " + x + ": it must be a finite number");
        }
    }
}
