package lagrange.animation;

import java.util.List;
import java.util.Optional;
import lagrange.mode.Area;
import lagrange.mode.Grab;
import lagrange.mode.Mode;

/**
 * The animation mode: the user places keyframes of a disk (position, size, colour, orientation)
 * and plays the pose blended between them by {@link KeyframeBlend}, globally or locally.
 *
 * <p>Input: a press on a keyframe's disk (as drawn: centre and radius) selects it and a drag
 * moves it; a press on the {@link Timeline} (and a drag along it) pauses and sets the current
 * time there; a press elsewhere adds a keyframe there and selects it. Keys edit the selected
 * keyframe ({@link KeyframeEditor}, see {@link #help}); LEFT and RIGHT pause and step the time.
 * A refused action changes nothing and {@link #message} says why until the next action.
 * Keyframes are numbered from 0 in time order, as the lecture's P0, P1, ...
 *
 * <p>While playing, {@link #advance} loops from the first keyframe's time to the last's
 * ({@link Playback}). The blend and its path ({@link #PATH_SAMPLES} samples) are rebuilt once per
 * edit, not per frame.
 */
public final class AnimationModel implements Mode {

    /** Samples of the drawn path. */
    public static final int PATH_SAMPLES = 200;
    /** Pixels that '+' and '-' add to or take from the radius. */
    public static final double RADIUS_STEP = 5;
    /** Radians that 'a' and 'A' turn: 15 degrees. */
    public static final double ANGLE_STEP = Math.PI / 12;
    /** Seconds that LEFT and RIGHT step the time: one frame of a film at 30 frames per second. */
    public static final double TIME_STEP = 1.0 / 30;
    /** Centres closer than this pixels put one keyframe's number on another's: the mode says so. */
    public static final double STACKED = 16;

    private final Animation animation;
    private final KeyframeTrack track;
    private final Timeline timeline;
    private final Grab grab = new Grab();
    private final KeyframeEditor editor;
    /** The button went down on the timeline: drags set the time, they move no keyframe. */
    private boolean scrubbing;

    /** An empty animation in a whole window of the given size in pixels, its timeline {@link Timeline#atBottom at the bottom}. */
    public AnimationModel(double width, double height) {
        this(Area.window(width, height), Timeline.atBottom(width, height));
    }

    /** An empty animation whose keyframes' centres stay inside {@code area}, with its timeline there. */
    public AnimationModel(Area area, Timeline timeline) {
        animation = new Animation(area);
        track = animation.track();
        this.timeline = java.util.Objects.requireNonNull(timeline, "timeline");
        editor = new KeyframeEditor(animation, grab);
    }

    /**
     * Opens a saved animation: its keyframes by the track's rules ({@link KeyframeTrack#restore}:
     * a centre on the stage but outside the area is moved in, and {@link #message()} says so),
     * its scheme, playing state, selection and time, which must lie within the keyframes' times.
     * Returns "" or what was refused; a refused state changes nothing.
     */
    public String restore(AnimationState state) {
        return editor.restore(state);
    }

    @Override
    public String name() {
        return "animation";
    }

    @Override
    public String help() {
        return "click: add   drag: move   timeline, \u2190 / \u2192: time   0-9: select   + / -: size   c: colour\n"
                + "a / A: turn   [ / ]: earlier / later   g: global / local   SPACE: play   BACKSPACE: delete";
    }

    @Override
    public void press(double x, double y) {
        editor.clearMessage();
        if (track.size() > 0 && timeline.contains(x, y)) {
            scrubbing = true;
            scrubTo(x);
            return;
        }
        int hit = track.hit(x, y);
        if (hit >= 0) {
            grab.take(hit, x, y, track.get(hit).x(), track.get(hit).y());
            editor.select(hit);
            return;
        }
        editor.add(x, y);
    }

    @Override
    public void drag(double x, double y) {
        if (scrubbing) {
            scrubTo(x);
        } else if (grab.isHeld()) {
            track.move(grab.index(), grab.x(x), grab.y(y));
            editor.changed();
        }
    }

    @Override
    public void release() {
        grab.end();
        scrubbing = false;
    }

    @Override
    public void key(char key, double mouseX, double mouseY) {
        editor.key(key);
    }

    /** LEFT and RIGHT pause and step the time by {@link #TIME_STEP}, within the keyframes' times. */
    @Override
    public void arrow(Arrow arrow) {
        editor.clearMessage();
        if (arrow != Arrow.LEFT && arrow != Arrow.RIGHT) {
            return;
        }
        if (track.size() == 0) {
            editor.refuse("no time to step yet: click to add keyframes");
            return;
        }
        animation.playback().pause();
        double step = arrow == Arrow.RIGHT ? TIME_STEP : -TIME_STEP;
        animation.playback().seek(Math.max(firstTime(), Math.min(lastTime(), time() + step)));
    }

    @Override
    public void advance(double seconds) {
        animation.advance(seconds);
    }

    /** A refused action; else, with fewer than two keyframes, what to do next; else a stacked keyframe; else "". */
    @Override
    public String message() {
        return editor.message();
    }

    /** Where the timeline lies, which a press scrubs. */
    public Timeline timeline() {
        return timeline;
    }

    /** The keyframes in time order (unmodifiable, a snapshot). */
    public List<Keyframe> keyframes() {
        return animation.blend().keyframes();
    }

    /** The index of the selected keyframe, or -1 if none is. */
    public int selected() {
        return editor.selected();
    }

    /** The largest radius '+' gives a keyframe. */
    public double maxRadius() {
        return track.maxRadius();
    }

    /** GLOBAL or LOCAL ('g'). */
    public KeyframeBlend.Scheme scheme() {
        return animation.scheme();
    }

    /** The current blend (immutable): the raw, unclamped pose, and the support each pose depends on. */
    public KeyframeBlend blend() {
        return animation.blend();
    }

    /** Whether the animation plays (SPACE). */
    public boolean isPlaying() {
        return animation.playback().isPlaying();
    }

    /** The current time, seconds: within [first, last] keyframe time, 0 without keyframes. */
    public double time() {
        return animation.playback().time();
    }

    /** The first keyframe's time, or 0 without keyframes. */
    public double firstTime() {
        return animation.firstTime();
    }

    /** The last keyframe's time, or 0 without keyframes. */
    public double lastTime() {
        return animation.lastTime();
    }

    /** The pose at the current time, clamped for drawing; empty without keyframes. */
    public Optional<Keyframe> pose() {
        return animation.pose();
    }

    /** The path at {@link #PATH_SAMPLES} times (one sample with one keyframe, none with none). */
    public PathSamples path() {
        return animation.path();
    }

    /** Paused, at the time under px on the timeline. */
    private void scrubTo(double px) {
        animation.playback().pause();
        animation.playback().seek(timeline.timeAt(px, firstTime(), lastTime()));
    }
}
