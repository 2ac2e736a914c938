package lagrange.samples;

import java.util.Locale;
import lagrange.Nodes;

/** Where the function is sampled: equally spaced nodes, or Chebyshev's points (see {@link Nodes}). */
public enum NodeSet {

    EQUISPACED, CHEBYSHEV;

    /** n nodes on [a, b], ascending. */
    public double[] nodes(int n, double a, double b) {
        return this == EQUISPACED ? Nodes.equispaced(n, a, b) : Nodes.chebyshev(n, a, b);
    }

    /** The name files and the status give it: "equispaced" or "chebyshev". */
    public String label() {
        return name().toLowerCase(Locale.ROOT);
    }

    /** As the status says it: "equispaced" or "Chebyshev". */
    public String title() {
        return this == EQUISPACED ? "equispaced" : "Chebyshev";
    }

    public NodeSet other() {
        return this == EQUISPACED ? CHEBYSHEV : EQUISPACED;
    }
}
