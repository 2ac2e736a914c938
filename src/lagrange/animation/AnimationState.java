package lagrange.animation;

import java.util.List;

/**
 * What a saved animation holds, as a file gives it: read by {@code lagrange.files}, applied by
 * {@link AnimationModel#restore}, which checks it by the keyframes' own rules.
 *
 * @param keyframes the keyframes, which must be in time order
 * @param scheme global or local
 * @param time the current time, seconds
 * @param playing whether it plays
 * @param selected the selected keyframe, or -1 for none
 */
public record AnimationState(List<Keyframe> keyframes, KeyframeBlend.Scheme scheme, double time, boolean playing,
                             int selected) {

    public AnimationState {
        keyframes = List.copyOf(keyframes);
    }
}
