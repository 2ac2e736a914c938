package lagrange.animation;

import java.util.List;
import java.util.Optional;
import java.util.function.Supplier;
import lagrange.mode.Area;
import lagrange.mode.Grab;
import lagrange.mode.Mode;

/**
 * The animation mode: the user places keyframes of a disk (position, size, colour, orientation)
 * and plays the pose blended between them by {@link KeyframeBlend}, globally or locally.
 *
 * <p>Input: a press on a keyframe's disk (as drawn: centre and radius) selects it and a drag
 * moves it; a press elsewhere adds a keyframe there and selects it. Keys edit the selected
 * keyframe (see {@link #help}) under the rules of {@link KeyframeTrack}; a refused edit changes
 * nothing and {@link #message} says why until the next press or key. Keyframes are numbered from
 * 0 in time order, as the lecture's P0, P1, ...
 *
 * <p>While paused, the current time follows the selected keyframe, so that the pose shows it;
 * while playing, {@link #advance} loops from the first keyframe's time to the last's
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

    private final Animation animation;
    private final KeyframeTrack track;
    private final Grab grab = new Grab();
    private int selected = -1;
    private String refusal = "";

    /** An empty animation whose keyframes stay in a whole window of the given size in pixels. */
    public AnimationModel(double width, double height) {
        this(Area.window(width, height));
    }

    /** An empty animation whose keyframes' centres stay inside {@code area}. */
    public AnimationModel(Area area) {
        animation = new Animation(area);
        track = animation.track();
    }

    /**
     * Opens a saved animation: its keyframes by the track's rules ({@link KeyframeTrack#restore}),
     * its scheme, playing state, selection and time (clamped into the keyframes' times, as after
     * any edit). Returns "" or what was refused; a refused state changes nothing.
     */
    public String restore(AnimationState state) {
        if (state.selected() < -1 || state.selected() >= state.keyframes().size()) {
            return "selected is " + state.selected() + ": it must be a keyframe, 0 to "
                    + (state.keyframes().size() - 1) + ", or none";
        }
        String refused = track.restore(state.keyframes());
        if (refused.isEmpty()) {
            grab.end();
            refusal = "";
            selected = state.selected();
            if (scheme() != state.scheme()) {
                animation.toggleScheme();
            }
            if (isPlaying() != state.playing()) {
                animation.playback().toggle();
            }
            animation.playback().seek(state.time());
            animation.rebuild();
        }
        return refused;
    }

    @Override
    public String name() {
        return "animation";
    }

    @Override
    public String help() {
        return "click: add a keyframe   drag one: move it   0-9: select   + / -: size   c: colour   a / A: turn\n"
                + "[ / ]: earlier / later   g: global / local   SPACE: play / pause   BACKSPACE: delete   p: snap";
    }

    @Override
    public void press(double x, double y) {
        refusal = "";
        int hit = track.hit(x, y);
        if (hit >= 0) {
            grab.take(hit, x, y, track.get(hit).x(), track.get(hit).y());
            select(hit);
            return;
        }
        refusal = track.add(x, y);
        if (refusal.isEmpty()) {
            animation.rebuild();
            select(track.size() - 1);
        }
    }

    @Override
    public void drag(double x, double y) {
        if (grab.isHeld()) {
            track.move(grab.index(), grab.x(x), grab.y(y));
            changed();
        }
    }

    @Override
    public void release() {
        grab.end();
    }

    @Override
    public void key(char key, double mouseX, double mouseY) {
        switch (key) {
            case ' ' -> act(this::playOrPause);
            case 'g' -> act(animation::toggleScheme);
            case '+', '=' -> edit(() -> track.resize(selected, RADIUS_STEP));
            case '-' -> edit(() -> track.resize(selected, -RADIUS_STEP));
            case 'c' -> edit(() -> done(() -> track.recolour(selected)));
            case 'a' -> edit(() -> done(() -> track.turn(selected, ANGLE_STEP)));
            case 'A' -> edit(() -> done(() -> track.turn(selected, -ANGLE_STEP)));
            case '[' -> edit(() -> track.retime(selected, -1));
            case ']' -> edit(() -> track.retime(selected, 1));
            case '\b', '\u007f' -> edit(this::deleteSelected);
            default -> {
                if (key >= '0' && key <= '9') {
                    act(() -> selectByNumber(key - '0'));
                }
            }
        }
    }

    @Override
    public void advance(double seconds) {
        animation.advance(seconds);
    }

    /** A refused edit; else, with fewer than two keyframes, what to do next; else "". */
    @Override
    public String message() {
        if (!refusal.isEmpty()) {
            return refusal;
        }
        if (track.size() == 0) {
            return "click to add keyframes";
        }
        return track.size() == 1 ? "one keyframe stands still: click to add another" : "";
    }

    /** The keyframes in time order (unmodifiable, a snapshot). */
    public List<Keyframe> keyframes() {
        return animation.blend().keyframes();
    }

    /** The index of the selected keyframe, or -1 if none is. */
    public int selected() {
        return selected;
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

    /** A key that needs no selection. */
    private void act(Runnable action) {
        refusal = "";
        action.run();
    }

    /** A key that changes the selected keyframe: refused without one, or by the track's rules. */
    private void edit(Supplier<String> change) {
        refusal = "";
        if (selected < 0) {
            refusal = track.size() == 0 ? "click to add a keyframe first" : "select a keyframe first: click its disk or type its number";
            return;
        }
        refusal = change.get();
        changed();
    }

    /** An edit that cannot be refused. */
    private static String done(Runnable change) {
        change.run();
        return "";
    }

    private void playOrPause() {
        if (track.size() == 0 && !isPlaying()) {
            refusal = "nothing to play yet: click to add keyframes";
            return;
        }
        animation.playback().toggle();
    }

    private String deleteSelected() {
        track.remove(selected);
        selected = -1;
        grab.end(); // the held keyframe may be the one deleted
        return "";
    }

    private void selectByNumber(int number) {
        if (number >= track.size()) {
            refusal = track.size() == 0 ? "no keyframes yet: click to add one"
                    : "no keyframe " + number + ": they are numbered 0 to " + (track.size() - 1);
            return;
        }
        grab.end(); // a drag goes on moving the keyframe it grabbed, or nothing
        select(number);
    }

    private void select(int index) {
        selected = index;
        followSelection();
    }

    private void changed() {
        animation.rebuild();
        followSelection();
    }

    /** While paused the pose shows the selected keyframe; playing goes on undisturbed. */
    private void followSelection() {
        if (!isPlaying() && selected >= 0) {
            animation.playback().seek(track.get(selected).time());
        }
    }
}
