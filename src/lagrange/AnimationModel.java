package lagrange;

import java.util.List;
import java.util.Optional;
import java.util.function.Supplier;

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

    private final KeyframeTrack track;
    private final Playback playback = new Playback();
    private KeyframeBlend.Scheme scheme = KeyframeBlend.Scheme.GLOBAL;
    private KeyframeBlend blend = new KeyframeBlend(List.of(), scheme);
    private PathSamples path = PathSamples.empty();
    private int selected = -1;
    private boolean dragging;
    private double grabX;
    private double grabY;
    private String refusal = "";

    /** An empty animation whose keyframes stay in a whole window of the given size in pixels. */
    public AnimationModel(double width, double height) {
        this(Area.window(width, height));
    }

    /** An empty animation whose keyframes' centres stay inside {@code area}. */
    public AnimationModel(Area area) {
        track = new KeyframeTrack(area);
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
        dragging = hit >= 0;
        if (dragging) {
            // keep the grabbed point under the mouse rather than jump the centre to it
            grabX = x - track.get(hit).x();
            grabY = y - track.get(hit).y();
            select(hit);
            return;
        }
        refusal = track.add(x, y);
        if (refusal.isEmpty()) {
            rebuild();
            select(track.size() - 1);
        }
    }

    @Override
    public void drag(double x, double y) {
        if (dragging) {
            track.move(selected, x - grabX, y - grabY);
            changed();
        }
    }

    @Override
    public void release() {
        dragging = false;
    }

    @Override
    public void key(char key, double mouseX, double mouseY) {
        switch (key) {
            case ' ' -> act(this::playOrPause);
            case 'g' -> act(this::toggleScheme);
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
        playback.advance(seconds, firstTime(), lastTime());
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
        return blend.keyframes();
    }

    /** The index of the selected keyframe, or -1 if none is. */
    public int selected() {
        return selected;
    }

    /** GLOBAL or LOCAL ('g'). */
    public KeyframeBlend.Scheme scheme() {
        return scheme;
    }

    /** The current blend (immutable): the raw, unclamped pose, and the support each pose depends on. */
    public KeyframeBlend blend() {
        return blend;
    }

    /** Whether the animation plays (SPACE). */
    public boolean isPlaying() {
        return playback.isPlaying();
    }

    /** The current time, seconds: within [first, last] keyframe time, 0 without keyframes. */
    public double time() {
        return playback.time();
    }

    /** The first keyframe's time, or 0 without keyframes. */
    public double firstTime() {
        return track.size() == 0 ? 0 : track.get(0).time();
    }

    /** The last keyframe's time, or 0 without keyframes. */
    public double lastTime() {
        return track.size() == 0 ? 0 : track.get(track.size() - 1).time();
    }

    /** The pose at the current time, clamped for drawing; empty without keyframes. */
    public Optional<Keyframe> pose() {
        return blend.drawablePoseAt(playback.time());
    }

    /** The path at {@link #PATH_SAMPLES} times (one sample with one keyframe, none with none). */
    public PathSamples path() {
        return path;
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
        if (track.size() == 0 && !playback.isPlaying()) {
            refusal = "nothing to play yet: click to add keyframes";
            return;
        }
        playback.toggle();
    }

    private void toggleScheme() {
        scheme = scheme.toggled();
        rebuild();
    }

    private String deleteSelected() {
        track.remove(selected);
        selected = -1;
        dragging = false;
        return "";
    }

    private void selectByNumber(int number) {
        if (number >= track.size()) {
            refusal = track.size() == 0 ? "no keyframes yet: click to add one"
                    : "no keyframe " + number + ": they are numbered 0 to " + (track.size() - 1);
            return;
        }
        dragging = false; // a drag goes on moving the keyframe it grabbed, or nothing
        select(number);
    }

    private void select(int index) {
        selected = index;
        followSelection();
    }

    private void changed() {
        rebuild();
        followSelection();
    }

    /** While paused the pose shows the selected keyframe; playing goes on undisturbed. */
    private void followSelection() {
        if (!playback.isPlaying() && selected >= 0) {
            playback.seek(track.get(selected).time());
        }
    }

    private void rebuild() {
        blend = new KeyframeBlend(track.keyframes(), scheme);
        path = blend.samplePath(PATH_SAMPLES);
        playback.keepWithin(firstTime(), lastTime());
    }
}
