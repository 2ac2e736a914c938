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

    public static void requireFinite(double x, String name) {
        if (!Double.isFinite(x)) {
            throw new IllegalArgumentException(name + " is " + x + ": it must be a finite number");
        }
    }
}
