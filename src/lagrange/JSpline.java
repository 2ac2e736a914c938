package lagrange;

/**
 * The rounds of {@link Subdivision#jSpline}, Rossignac and Schaefer's J_s split-and-tweak scheme
 * on an open polyline (see there for the rules). The displacements D_j of one round live in one
 * flat array, reused by every round, so that a round allocates nothing but its new points.
 */
final class JSpline implements Refinement.Round {

    private final double s;
    private final int dimension;

    /** D_j of inner vertex j at [j * dimension, (j + 1) * dimension). */
    private final double[] displacements;

    JSpline(double s, int curveLength, int dimension) {
        this.s = s;
        this.dimension = dimension;
        // the last round has the most vertices: every other point of the curve
        this.displacements = new double[((curveLength - 1) / 2 + 1) * dimension];
    }

    @Override
    public void insertMidpoints(double[][] curve, int step) {
        int last = (curve.length - 1) / step;
        // with two vertices there is no inner one, no D: the segment stays straight
        boolean straight = last < 2;
        for (int j = 1; j < last; j++) {
            double[] before = curve[(j - 1) * step];
            double[] vertex = curve[j * step];
            double[] after = curve[(j + 1) * step];
            for (int d = 0; d < dimension; d++) {
                displacements[j * dimension + d] = (before[d] + after[d]) / 8 - vertex[d] / 4;
            }
        }
        // the split: from the old vertices and their D, before the tweak moves them
        for (int j = 0; j < last; j++) {
            double[] start = curve[j * step];
            double[] end = curve[(j + 1) * step];
            // D_0 = D_1 and D_last = D_last-1: the end vertices borrow their neighbour's D
            int startD = Math.max(j, 1) * dimension;
            int endD = Math.min(j + 1, last - 1) * dimension;
            double[] midpoint = new double[dimension];
            for (int d = 0; d < dimension; d++) {
                double bend = straight ? 0
                        : (displacements[startD + d] + displacements[endD + d]) / 2;
                midpoint[d] = (start[d] + end[d]) / 2 - (1 - s) * bend;
            }
            curve[j * step + step / 2] = midpoint;
        }
        // the tweak: inner vertices only, the two ends stay
        for (int j = 1; j < last; j++) {
            double[] vertex = curve[j * step];
            for (int d = 0; d < dimension; d++) {
                vertex[d] += s * displacements[j * dimension + d];
            }
        }
    }
}
