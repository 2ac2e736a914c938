package lagrange;

/**
 * One Lagrange weight, w[i](t) = prod over k != i of (t - ts[k]) / (ts[i] - ts[k]), numerator and
 * denominator each multiplied out before the one division, so that weights that are ratios of
 * small integers come out correctly rounded.
 *
 * <p>The products are taken in doubles first. If one of them overflows or rounds into the
 * subnormal range on the way (200 nodes, or nodes 1e300 or 1e-300 apart), they are taken again in
 * {@link ScaledDouble}s, which round as the doubles but carry their own exponent: the weight is
 * then correct though no product would fit a double.
 */
final class LagrangeWeights {

    private LagrangeWeights() {
    }

    /** w[i](t); infinite when the weight itself overflows the double range. Unchecked. */
    static double weight(double[] ts, int i, double t) {
        double numerator = 1;
        double denominator = 1;
        // the smallest magnitude on the way: below the normal range, bits were lost
        double smallest = 1;
        for (int k = 0; k < ts.length; k++) {
            if (k != i) {
                numerator *= t - ts[k];
                denominator *= ts[i] - ts[k];
                smallest = Math.min(smallest, Math.min(Math.abs(numerator), Math.abs(denominator)));
            }
        }
        if (smallest >= Double.MIN_NORMAL && Double.isFinite(numerator) && Double.isFinite(denominator)) {
            return numerator / denominator;
        }
        return scaledWeight(ts, i, t);
    }

    /** The same products in the same order, in ScaledDoubles. */
    private static double scaledWeight(double[] ts, int i, double t) {
        ScaledDouble numerator = ScaledDouble.ONE;
        ScaledDouble denominator = ScaledDouble.ONE;
        for (int k = 0; k < ts.length; k++) {
            if (k != i) {
                numerator = numerator.times(ScaledDouble.difference(t, ts[k]));
                denominator = denominator.times(ScaledDouble.difference(ts[i], ts[k]));
            }
        }
        return numerator.over(denominator).toDouble();
    }
}
