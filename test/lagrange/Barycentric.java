package lagrange;

/**
 * The barycentric form of the Lagrange polynomial (Berrut and Trefethen, "Barycentric Lagrange
 * Interpolation", SIAM Review 46(3), 2004), the benchmark's reference for what plotting can
 * cost: the weights {@code w[j] = 1 / prod over k != j of (ts[j] - ts[k])} once, O(n^2), then
 * each value by the first barycentric form (the "modified Lagrange formula")
 * {@code P(t) = l(t) sum(w[j] / (t - ts[j]) * ps[j])} with {@code l(t) = prod (t - ts[j])},
 * O(n), exactly ps[j] at t == ts[j]. The first form, not the second (the ratio of two sums), as
 * it is backward stable for any nodes (Higham 2004): its error is a few n ulps of
 * max |ps| times the sum of |Lagrange weights at t|, the bound NevilleAgreementTest checks.
 * Test code only: the sketch keeps Neville's algorithm, which is what it teaches.
 * Inputs are trusted (distinct finite nodes), as the callers build them.
 */
public final class Barycentric {

    private final double[] ts;
    private final double[] ps;
    private final double[] weights;

    /** The polynomial through (ts[i], ps[i]); the arrays are copied. O(n^2). */
    public Barycentric(double[] ts, double[] ps) {
        this.ts = ts.clone();
        this.ps = ps.clone();
        weights = new double[ts.length];
        for (int j = 0; j < ts.length; j++) {
            double product = 1;
            for (int k = 0; k < ts.length; k++) {
                if (k != j) {
                    product *= ts[j] - ts[k];
                }
            }
            weights[j] = 1 / product;
        }
    }

    /** P(t). O(n). */
    public double value(double t) {
        double nodePolynomial = 1;
        double sum = 0;
        for (int j = 0; j < ts.length; j++) {
            double difference = t - ts[j];
            if (difference == 0) {
                return ps[j];
            }
            nodePolynomial *= difference;
            sum += weights[j] / difference * ps[j];
        }
        return nodePolynomial * sum;
    }
}
