package lagrange.animation;

import java.util.Arrays;
import java.util.List;
import java.util.Objects;
import java.util.Optional;
import lagrange.Neville;
import lagrange.Validation;

/**
 * The lecture's "from functions to curves and animations": keyframes at times t_i, and at any
 * time t a pose whose every attribute (x, y, radius, red, green, blue, angle) is interpolated
 * separately by {@link Neville#iterative} over the keyframe times. Immutable.
 *
 * <p>Two schemes choose the keyframes a pose depends on, its {@link #support}:
 * {@link Scheme#GLOBAL}, the polynomial through all keyframes, and {@link Scheme#LOCAL}, the cubic
 * through the two keyframes whose times bracket t and one more on each side (three on the first
 * and last interval, all when there are fewer than four). The local scheme answers the lecture's
 * "drawback of polynomial interpolation": moving one keyframe changes the animation only within
 * two intervals of it.
 *
 * <p>Times outside [first, last] are clamped to the ends. With one keyframe every pose is that
 * keyframe; with none there is no pose, and {@link #poseAt} returns an empty Optional.
 */
public final class KeyframeBlend {

    /** Which keyframes each pose is interpolated from. */
    public enum Scheme {
        GLOBAL, LOCAL;

        /** The lower-case name shown to users, "global" or "local". */
        public String label() {
            return name().toLowerCase(java.util.Locale.ROOT);
        }

        /** The other scheme. */
        public Scheme toggled() {
            return this == GLOBAL ? LOCAL : GLOBAL;
        }
    }

    /** The keyframes first..last (indices, both included) that a pose is interpolated from. */
    public record Span(int first, int last) {
        /** How many keyframes the span holds: the degree of its polynomial plus one. */
        public int size() {
            return last - first + 1;
        }
    }

    private final List<Keyframe> keyframes;
    private final Scheme scheme;
    private final double[] times;
    /** values[a][i] is attribute a of keyframe i. */
    private final double[][] values;

    /**
     * The blend of these keyframes (copied) with this scheme.
     *
     * @throws IllegalArgumentException if the keyframes' times are not strictly increasing
     * @throws NullPointerException if the list, a keyframe or the scheme is null
     */
    public KeyframeBlend(List<Keyframe> keyframes, Scheme scheme) {
        this.keyframes = List.copyOf(keyframes);
        this.scheme = Objects.requireNonNull(scheme, "scheme");
        int n = this.keyframes.size();
        times = new double[n];
        values = new double[Keyframe.Attribute.values().length][n];
        for (int i = 0; i < n; i++) {
            Keyframe keyframe = this.keyframes.get(i);
            times[i] = keyframe.time();
            if (i > 0 && !(times[i - 1] < times[i])) {
                throw new IllegalArgumentException("keyframe " + i + " is at " + times[i] + " s, not after keyframe "
                        + (i - 1) + " at " + times[i - 1] + " s: times must be strictly increasing");
            }
            for (Keyframe.Attribute attribute : Keyframe.Attribute.values()) {
                values[attribute.ordinal()][i] = attribute.of(keyframe);
            }
        }
    }

    /** The keyframes, in time order (unmodifiable). */
    public List<Keyframe> keyframes() {
        return keyframes;
    }

    /** The scheme. */
    public Scheme scheme() {
        return scheme;
    }

    /** Whether there are no keyframes, hence no pose and no path. */
    public boolean isEmpty() {
        return keyframes.isEmpty();
    }

    /**
     * t clamped to [first, last] keyframe time.
     *
     * @throws IllegalArgumentException if t is not finite
     * @throws IllegalStateException if there are no keyframes
     */
    public double clampTime(double t) {
        Validation.requireFinite(t, "t");
        requireKeyframes();
        return Math.min(times[times.length - 1], Math.max(times[0], t));
    }

    /**
     * The keyframes the pose at t (clamped) is interpolated from: all of them for GLOBAL; for
     * LOCAL, with k the interval t_k &lt;= t &lt;= t_k+1 (the later one when t is a keyframe's
     * time), keyframes k-1..k+2 cut to the existing ones. O(log n).
     *
     * @throws IllegalArgumentException if t is not finite
     * @throws IllegalStateException if there are no keyframes
     */
    public Span support(double t) {
        double clamped = clampTime(t);
        int last = times.length - 1;
        if (scheme == Scheme.GLOBAL) {
            return new Span(0, last);
        }
        int found = Arrays.binarySearch(times, clamped);
        // the interval's start: the last keyframe at or before t, never the last keyframe itself
        int start = found >= 0 ? found : -found - 2;
        int interval = Math.max(0, Math.min(start, last - 1));
        return new Span(Math.max(0, interval - 1), Math.min(last, interval + 2));
    }

    /**
     * The blended pose at t (clamped to [first, last]), with the clamped t as its time; at a
     * keyframe's time, that keyframe itself. The pose is not clamped: between keyframes the
     * radius may turn negative and channels leave 0..255 (see {@link #drawablePoseAt}).
     * Cost: 7 Neville evaluations over the support, O(s^2) each for s keyframes in it.
     *
     * @return the pose, or empty if there are no keyframes
     * @throws IllegalArgumentException if t is not finite
     */
    public Optional<Keyframe> poseAt(double t) {
        Validation.requireFinite(t, "t");
        if (isEmpty()) {
            return Optional.empty();
        }
        double clamped = clampTime(t);
        int found = Arrays.binarySearch(times, clamped);
        if (found >= 0) {
            return Optional.of(keyframes.get(found));
        }
        Span span = support(clamped);
        double[] spanTimes = Arrays.copyOfRange(times, span.first(), span.last() + 1);
        double[] pose = new double[values.length];
        for (int a = 0; a < values.length; a++) {
            double[] spanValues = Arrays.copyOfRange(values[a], span.first(), span.last() + 1);
            pose[a] = Neville.iterative(spanTimes, spanValues, clamped);
        }
        return Optional.of(Keyframe.of(clamped, pose));
    }

    /**
     * {@link #poseAt} made drawable by {@link Keyframe#clamped}: radius at least 0, channels in
     * 0..255.
     *
     * @throws IllegalArgumentException if t is not finite
     */
    public Optional<Keyframe> drawablePoseAt(double t) {
        return poseAt(t).map(Keyframe::clamped);
    }

    /**
     * The path (x, y) at {@code count} evenly spaced times from the first keyframe's time to the
     * last's, both included exactly; one sample with one keyframe, none with none. Cost: count
     * poses, O(count * s^2). Compute it once per edit, not once per frame.
     *
     * @throws IllegalArgumentException if count &lt; 2
     */
    public PathSamples samplePath(int count) {
        if (count < 2) {
            throw new IllegalArgumentException("count is " + count + ": a path needs at least 2 samples");
        }
        if (isEmpty()) {
            return PathSamples.empty();
        }
        int samples = times.length == 1 ? 1 : count;
        double first = times[0];
        double last = times[times.length - 1];
        double[] at = new double[samples];
        double[] xs = new double[samples];
        double[] ys = new double[samples];
        for (int i = 0; i < samples; i++) {
            double t = i == samples - 1 ? last : first + (last - first) * i / (samples - 1);
            Keyframe pose = poseAt(t).orElseThrow();
            at[i] = pose.time();
            xs[i] = pose.x();
            ys[i] = pose.y();
        }
        return new PathSamples(at, xs, ys);
    }

    private void requireKeyframes() {
        if (isEmpty()) {
            throw new IllegalStateException("there are no keyframes: add one first");
        }
    }
}
