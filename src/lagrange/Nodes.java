package lagrange;

/**
 * Where to sample a function on [a, b] for interpolation: equally spaced nodes, which make the
 * polynomial swing near the ends as n grows (Runge 1901), or Chebyshev's points, crowded towards
 * the ends, whose polynomial converges for every smooth function. Both in ascending order, n
 * distinct finite nodes, a new array each call.
 */
public final class Nodes {

    private Nodes() {
    }

    /**
     * n equally spaced nodes from a to b: x_k = a + k (b - a) / (n - 1), k = 0..n-1, computed
     * from the nearer end (b - (n - 1 - k)(b - a) / (n - 1) for the upper half), so that the
     * first is exactly a, the last exactly b and the nodes of [-c, c] are symmetric to the bit.
     * One node is the middle (a + b) / 2. O(n).
     *
     * @throws IllegalArgumentException if n < 1, a or b is not finite, a >= b, b - a overflows,
     *     or the interval is too short for n distinct doubles
     */
    public static double[] equispaced(int n, double a, double b) {
        double width = requireInterval(n, a, b);
        double[] nodes = new double[n];
        if (n == 1) {
            nodes[0] = a + width / 2;
            return requireDistinct(nodes, n, a, b);
        }
        for (int k = 0; k < n; k++) {
            int fromEnd = n - 1 - k;
            nodes[k] = k <= fromEnd ? a + k * width / (n - 1) : b - fromEnd * width / (n - 1);
        }
        return requireDistinct(nodes, n, a, b);
    }

    /**
     * Chebyshev's n points on [a, b], the roots of the Chebyshev polynomial T_n mapped there:
     * x_k = (a + b)/2 + (b - a)/2 cos((2k + 1) pi / (2n)), k = 0..n-1, returned in ascending
     * order (the k = n-1 node first). They lie strictly inside (a, b). O(n). The cosine is
     * StrictMath's, the same to the bit on every surface.
     *
     * @throws IllegalArgumentException if n < 1, a or b is not finite, a >= b, b - a overflows,
     *     or the interval is too short for n distinct doubles
     */
    public static double[] chebyshev(int n, double a, double b) {
        double width = requireInterval(n, a, b);
        double middle = a + width / 2;
        double[] nodes = new double[n];
        for (int k = 0; k < n; k++) {
            nodes[n - 1 - k] = middle + width / 2 * StrictMath.cos((2 * k + 1) * Math.PI / (2 * n));
        }
        return requireDistinct(nodes, n, a, b);
    }

    /** The width b - a, once the count and the interval are checked. */
    private static double requireInterval(int n, double a, double b) {
        if (n < 1) {
            throw new IllegalArgumentException("n is " + n + ": at least one node is needed");
        }
        Validation.requireFinite(a, "a");
        Validation.requireFinite(b, "b");
        if (!(a < b)) {
            throw new IllegalArgumentException("the interval [" + a + ", " + b + "] is empty: a must be below b");
        }
        double width = b - a;
        if (!Double.isFinite(width)) {
            throw new IllegalArgumentException("the interval [" + a + ", " + b + "] is wider than a double holds");
        }
        return width;
    }

    private static double[] requireDistinct(double[] nodes, int n, double a, double b) {
        for (int k = 1; k < n; k++) {
            if (!(nodes[k - 1] < nodes[k])) {
                throw new IllegalArgumentException("[" + a + ", " + b + "] is too short for " + n
                        + " distinct nodes: nodes " + (k - 1) + " and " + k + " are both " + nodes[k]);
            }
        }
        return nodes;
    }
}
