package lagrange.animation;

import java.util.List;
import java.util.Optional;
import lagrange.mode.Area;

/**
 * The animation as it stands: the user's keyframes, the scheme that blends them, the blend and
 * its path rebuilt once per edit (never per frame), and the clock that plays it. What an input
 * does to it is {@link AnimationModel}'s business.
 */
final class Animation {

    private final KeyframeTrack track;
    private final Playback playback = new Playback();
    private KeyframeBlend.Scheme scheme = KeyframeBlend.Scheme.GLOBAL;
    private KeyframeBlend blend = new KeyframeBlend(List.of(), scheme);
    private PathSamples path = PathSamples.empty();

    /** No keyframes yet; their centres will stay inside {@code area}. */
    Animation(Area area) {
        track = new KeyframeTrack(area);
    }

    /** The keyframes' rules and edits; call {@link #rebuild} after an edit. */
    KeyframeTrack track() {
        return track;
    }

    KeyframeBlend.Scheme scheme() {
        return scheme;
    }

    void toggleScheme() {
        scheme = scheme.toggled();
        rebuild();
    }

    KeyframeBlend blend() {
        return blend;
    }

    PathSamples path() {
        return path;
    }

    Playback playback() {
        return playback;
    }

    double firstTime() {
        return track.size() == 0 ? 0 : track.get(0).time();
    }

    double lastTime() {
        return track.size() == 0 ? 0 : track.get(track.size() - 1).time();
    }

    /** The pose at the current time, clamped for drawing; empty without keyframes. */
    Optional<Keyframe> pose() {
        return blend.drawablePoseAt(playback.time());
    }

    /** Time goes on by {@code seconds}, looping within the keyframes' times while playing. */
    void advance(double seconds) {
        playback.advance(seconds, firstTime(), lastTime());
    }

    /** After an edit of the track or the scheme: the blend, its path, and a time within range. */
    void rebuild() {
        blend = new KeyframeBlend(track.keyframes(), scheme);
        path = blend.samplePath(AnimationModel.PATH_SAMPLES);
        playback.keepWithin(firstTime(), lastTime());
    }
}
