package lagrange.animation;

import lagrange.mode.Area;
import lagrange.mode.Decimals;
import lagrange.mode.Words;

/**
 * The animation's status line: which polynomial the pose comes from, the time, whether it plays,
 * which keyframe is selected; then, on a line of its own, what is surprising in the pose now (the
 * disk off the window, a size or colour no keyframe has) and why.
 */
public final class AnimationStatus {

    private static final String GAP = "   ";

    private AnimationStatus() {
    }

    /** The status of the animation drawn in {@code window}; a newline before the notes, if any. */
    public static String of(AnimationModel animation, Area window) {
        int count = animation.keyframes().size();
        String scheme = animation.scheme().label();
        if (count == 0) {
            return "no keyframes yet" + GAP + "scheme: " + scheme;
        }
        String state = scheme + ": " + source(animation, count) + GAP + "t = " + seconds(animation.time()) + GAP
                + (animation.isPlaying() ? "playing" : "paused") + GAP
                + (animation.selected() >= 0 ? "selected: " + animation.selected() : "none selected");
        boolean offWindow = animation.pose().filter(pose -> !window.contains(pose.x(), pose.y(), 0)).isPresent();
        String notes = Overshoot.told(offWindow, Overshoot.at(animation.blend(), animation.time()), animation.scheme());
        return notes.isEmpty() ? state : state + "\n" + notes;
    }

    /** The keyframes the pose is interpolated from, counted right. */
    private static String source(AnimationModel animation, int count) {
        if (count == 1) {
            return "one keyframe, standing still";
        }
        if (animation.scheme() == KeyframeBlend.Scheme.GLOBAL) {
            return "through " + (count == 2 ? "both keyframes" : "all " + Words.count(count, "keyframe"));
        }
        int used = animation.blend().support(animation.time()).size();
        return "the " + Words.count(used, "keyframe") + " around t";
    }

    /** A time as the window shows it, in seconds to the hundredth. */
    public static String seconds(double t) {
        return Decimals.fixed(t, 2) + " s";
    }
}
