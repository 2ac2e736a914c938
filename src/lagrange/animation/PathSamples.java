package lagrange.animation;

import java.util.Objects;
import lagrange.Validation;

/**
 * The animated disk's path sampled at increasing times: positions (x, y) in window pixels, to be
 * drawn as one polyline. Immutable: the arrays are copied in and out.
 */
public final class PathSamples {

    private static final PathSamples EMPTY = new PathSamples(new double[0], new double[0], new double[0]);

    private final double[] times;
    private final double[] xs;
    private final double[] ys;

    /**
     * The samples (times[i], xs[i], ys[i]); the arrays are copied.
     *
     * @throws IllegalArgumentException if the arrays differ in length or a number is not finite
     */
    public PathSamples(double[] times, double[] xs, double[] ys) {
        Objects.requireNonNull(times, "times");
        Objects.requireNonNull(xs, "xs");
        Objects.requireNonNull(ys, "ys");
        if (xs.length != times.length || ys.length != times.length) {
            throw new IllegalArgumentException("times, xs and ys have " + times.length + ", "
                    + xs.length + " and " + ys.length + " entries: they must be of the same length");
        }
        for (int i = 0; i < times.length; i++) {
            Validation.requireFinite(times[i], "times[" + i + "]");
            Validation.requireFinite(xs[i], "xs[" + i + "]");
            Validation.requireFinite(ys[i], "ys[" + i + "]");
        }
        this.times = times.clone();
        this.xs = xs.clone();
        this.ys = ys.clone();
    }

    /** No samples: the path of an animation without keyframes. */
    public static PathSamples empty() {
        return EMPTY;
    }

    /** How many samples there are. */
    public int size() {
        return times.length;
    }

    /** The time of sample i, seconds. */
    public double time(int i) {
        return times[i];
    }

    /** The x of sample i, pixels. */
    public double x(int i) {
        return xs[i];
    }

    /** The y of sample i, pixels. */
    public double y(int i) {
        return ys[i];
    }

    /** A copy of the sample times. */
    double[] times() {
        return times.clone();
    }

    /** A copy of the xs. */
    double[] xs() {
        return xs.clone();
    }

    /** A copy of the ys. */
    double[] ys() {
        return ys.clone();
    }
}
