package lagrange.animation;

import lagrange.Validation;

/**
 * The animation's clock: the current time and whether it runs. Playing loops over
 * [first, last]: when the time passes the last keyframe's time it starts again from the first.
 * A small mutable value owned by {@link AnimationModel}.
 */
public final class Playback {

    private boolean playing;
    private double time;

    /** Whether the clock runs. */
    public boolean isPlaying() {
        return playing;
    }

    /** The current time, seconds. */
    public double time() {
        return time;
    }

    /** Plays if paused, pauses if playing. */
    public void toggle() {
        playing = !playing;
    }

    /** Stops the clock; it stays paused if it was. */
    public void pause() {
        playing = false;
    }

    /**
     * Sets the current time.
     *
     * @throws IllegalArgumentException if t is not finite
     */
    public void seek(double t) {
        Validation.requireFinite(t, "t");
        time = t;
    }

    /**
     * While playing, moves the time on by {@code seconds}, looped into [first, last): the time
     * becomes first + (time + seconds - first) mod (last - first). Nothing moves when paused or
     * when first == last (a single keyframe stands still). O(1) however long the step.
     *
     * @throws IllegalArgumentException if seconds is negative or not finite, or last &lt; first
     */
    public void advance(double seconds, double first, double last) {
        if (!(seconds >= 0 && Double.isFinite(seconds))) {
            throw new IllegalArgumentException("seconds is " + seconds + ": time only goes on, by a finite amount");
        }
        Validation.requireFinite(first, "first");
        Validation.requireFinite(last, "last");
        if (last < first) {
            throw new IllegalArgumentException("the loop [" + first + ", " + last + "] ends before it starts");
        }
        if (playing && last > first) {
            double looped = first + (Math.max(time, first) + seconds - first) % (last - first);
            // round-off may land a hair past last; the loop then starts over
            time = looped < last ? looped : first;
        }
    }

    /** Clamps the time into [first, last], after keyframes changed under it. */
    public void keepWithin(double first, double last) {
        time = Math.min(last, Math.max(first, time));
    }
}
