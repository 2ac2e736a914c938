package lagrange.animation;

import java.util.EnumSet;
import java.util.List;
import java.util.Set;

/**
 * Where the blend takes the disk's size or colour outside what the keyframes hold: the lecture's
 * "lack of local control" seen in one pose (a dark green disk between blue and purple keyframes).
 * Position and angle are left out: a path is meant to leave the keyframes' box, a size or a
 * colour the user never chose is the surprise.
 */
public final class Overshoot {

    /** Size and colour, the attributes whose overshoot is told. */
    private static final Set<Keyframe.Attribute> TOLD = EnumSet.of(Keyframe.Attribute.RADIUS,
            Keyframe.Attribute.RED, Keyframe.Attribute.GREEN, Keyframe.Attribute.BLUE);
    /** The least overshoot worth a word: one colour level, one pixel of radius, the least the eye sees. */
    static final double VISIBLE = 1;

    private Overshoot() {
    }

    /**
     * The size and colour attributes of the blended pose at t that lie more than {@link #VISIBLE}
     * outside the range of that attribute over all keyframes; empty without keyframes.
     *
     * @throws IllegalArgumentException if t is not finite
     */
    public static Set<Keyframe.Attribute> at(KeyframeBlend blend, double t) {
        Set<Keyframe.Attribute> outside = EnumSet.noneOf(Keyframe.Attribute.class);
        blend.poseAt(t).ifPresent(pose -> {
            List<Keyframe> keyframes = blend.keyframes();
            for (Keyframe.Attribute attribute : TOLD) {
                double value = attribute.of(pose);
                double low = keyframes.stream().mapToDouble(attribute::of).min().orElseThrow();
                double high = keyframes.stream().mapToDouble(attribute::of).max().orElseThrow();
                if (value < low - VISIBLE || value > high + VISIBLE) {
                    outside.add(attribute);
                }
            }
        });
        return outside;
    }

    /**
     * A few words for the status line on what is surprising in the pose, or "" when nothing is:
     * the disk off the window, a size or colour outside the keyframes' ("size", "colour", or
     * both), and why, with the way out under the global scheme.
     */
    public static String told(boolean offWindow, Set<Keyframe.Attribute> outside, KeyframeBlend.Scheme scheme) {
        boolean size = outside.contains(Keyframe.Attribute.RADIUS);
        boolean colour = outside.size() > (size ? 1 : 0);
        String overshoots = size && colour ? "size and colour overshoot" : size ? "size overshoots"
                : colour ? "colour overshoots" : "";
        String what = offWindow && !overshoots.isEmpty() ? "off the window, " + overshoots
                : offWindow ? "the disk is off the window" : overshoots.isEmpty() ? "" : overshoots + " the keyframes";
        if (what.isEmpty()) {
            return "";
        }
        return what + ": " + (scheme == KeyframeBlend.Scheme.GLOBAL ? "a global polynomial does that; press g for local"
                : "a local cubic does that too, a little");
    }
}
