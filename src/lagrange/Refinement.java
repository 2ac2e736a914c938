package lagrange;

import java.util.function.Function;

/**
 * What {@link Subdivision}'s schemes share: the checks of the points and the merging of repeats,
 * the layout of m points at the multiples of 2^levels in the (m-1) * 2^levels + 1 of the curve,
 * the rounds from the coarsest, and the scaling that keeps huge coordinates clear of overflow.
 */
final class Refinement {

    /** One round of a scheme on the points at the multiples of step, writing those halfway. */
    interface Round {
        void insertMidpoints(double[][] curve, int step);
    }

    /**
     * Inputs whose largest coordinate passes 2^(1023 - HEADROOM) are refined scaled down by
     * 2^-HEADROOM (exactly, but for subnormal coordinates) and scaled back; smaller ones as they
     * are. Inside, lengths grow up to 2 sqrt(dimension) times the coordinates, three of them are
     * summed, and a weight next to an edge just above the negligible length stays below 2^40
     * (2^37 was measured): 2^64 leaves room for all of it, so that only a curve that truly leaves
     * the double range overflows.
     */
    private static final int HEADROOM = 64;

    private static final double LARGEST_UNSCALED = Math.scalb(1.0, Double.MAX_EXPONENT - HEADROOM);

    private Refinement() {
    }

    /**
     * Checks and merges the points, lays them out at the multiples of 2^levels, runs the rounds
     * from the coarsest, and scales back what was scaled down. Every point is computed once, in
     * place: round r fills the odd multiples of 2^levels / 2^r.
     *
     * @param keepsEveryPoint whether the scheme keeps every input point (else only the two ends):
     *     those are put back as given, in case scaling down rounded a tiny coordinate
     * @param what the call, for the message of an overflow, e.g. "refine (CHORDAL)"
     * @param remedy what the caller can do about an overflow
     */
    static double[][] run(double[][] points, int levels, Function<double[][], Round> scheme,
            boolean keepsEveryPoint, String what, String remedy) {
        double[][] corners = copyMergingRepeats(points);
        if (corners.length < 2) {
            return corners;
        }
        double[][] given = corners;
        boolean scaled = largestMagnitude(corners) > LARGEST_UNSCALED;
        if (scaled) {
            given = corners.clone();
            for (int i = 0; i < corners.length; i++) {
                corners[i] = scaledByPowerOfTwo(corners[i], -HEADROOM);
            }
        }
        int spacing = 1 << levels;
        double[][] curve = new double[(corners.length - 1) * spacing + 1][];
        for (int i = 0; i < corners.length; i++) {
            curve[i * spacing] = corners[i];
        }
        Round round = scheme.apply(curve);
        for (int step = spacing; step > 1; step /= 2) {
            round.insertMidpoints(curve, step);
        }
        for (int k = 0; k < curve.length; k++) {
            if (scaled) {
                curve[k] = scaledByPowerOfTwo(curve[k], HEADROOM);
            }
            requireInRange(curve[k], k, what, remedy);
        }
        for (int i = 0; i < given.length; i++) {
            if (keepsEveryPoint || i == 0 || i == given.length - 1) {
                curve[i * spacing] = given[i];
            }
        }
        return curve;
    }

    private static void requireInRange(double[] point, int index, String what, String remedy) {
        for (int d = 0; d < point.length; d++) {
            // NaN can only come from infinity minus infinity: an overflow as well
            if (!Double.isFinite(point[d])) {
                throw new IllegalArgumentException(what + ": the curve through these points "
                        + "overflows the double range at refined point " + index + ", coordinate "
                        + d + " (beyond ±" + Double.MAX_VALUE + "); " + remedy);
            }
        }
    }

    private static double largestMagnitude(double[][] points) {
        double largest = 0;
        for (double[] point : points) {
            for (double coordinate : point) {
                largest = Math.max(largest, Math.abs(coordinate));
            }
        }
        return largest;
    }

    /** A new point, 2^exponent times the given one: exact unless the result is subnormal. */
    private static double[] scaledByPowerOfTwo(double[] point, int exponent) {
        double[] scaled = new double[point.length];
        for (int d = 0; d < point.length; d++) {
            scaled[d] = Math.scalb(point[d], exponent);
        }
        return scaled;
    }

    /** Coordinates compared with ==, so that 0.0 and -0.0 are one place. */
    static boolean samePlace(double[] a, double[] b) {
        for (int d = 0; d < a.length; d++) {
            if (a[d] != b[d]) {
                return false;
            }
        }
        return true;
    }

    /** Checks the points and copies them, leaving out each point equal to the one before it. */
    private static double[][] copyMergingRepeats(double[][] points) {
        requirePoints(points);
        double[][] kept = new double[points.length][];
        int count = 0;
        for (double[] point : points) {
            if (count == 0 || !samePlace(kept[count - 1], point)) {
                kept[count++] = point.clone();
            }
        }
        return java.util.Arrays.copyOf(kept, count);
    }

    /**
     * Checks that there are points, each with finite coordinates, all of one dimension of at
     * least 1; the message names the first point and coordinate that is not.
     */
    static void requirePoints(double[][] points) {
        if (points == null) {
            throw new IllegalArgumentException("points is null");
        }
        for (int i = 0; i < points.length; i++) {
            double[] point = points[i];
            if (point == null) {
                throw new IllegalArgumentException("point " + i + " is null");
            }
            if (point.length == 0) {
                throw new IllegalArgumentException(
                        "point " + i + " has no coordinates: the dimension must be at least 1");
            }
            if (point.length != points[0].length) {
                throw new IllegalArgumentException("point " + i + " has " + point.length
                        + " coordinates but point 0 has " + points[0].length
                        + ": all points need the same dimension");
            }
            for (int d = 0; d < point.length; d++) {
                Validation.requireFinite(point[d], "point " + i + ", coordinate " + d);
            }
        }
    }
}
