package lagrange.animation;

import java.util.function.Supplier;
import lagrange.mode.Grab;
import lagrange.mode.Placement;
import lagrange.mode.Words;

/**
 * What the animation's keys and clicks do to its keyframes: the selection, the edits of the
 * selected keyframe under {@link KeyframeTrack}'s rules, and the one message that says why an
 * action was refused, which the next action clears. While paused, the current time follows the
 * selected keyframe, so that the pose shows it; playing goes on undisturbed.
 */
final class KeyframeEditor {

    private final Animation animation;
    private final KeyframeTrack track;
    /** The mouse's hold, ended when the keyframe it holds is no longer the one to move. */
    private final Grab grab;
    private int selected = -1;
    private String refusal = "";

    KeyframeEditor(Animation animation, Grab grab) {
        this.animation = animation;
        this.track = animation.track();
        this.grab = grab;
    }

    int selected() {
        return selected;
    }

    /** See {@link AnimationModel#restore}. */
    String restore(AnimationState state) {
        if (state.selected() < -1 || state.selected() >= state.keyframes().size()) {
            return "selected is " + state.selected() + ": it must be a keyframe, 0 to "
                    + (state.keyframes().size() - 1) + ", or none";
        }
        // the earliest and the latest time, whether or not the keyframes are in order (the track checks that)
        double first = state.keyframes().stream().mapToDouble(Keyframe::time).min().orElse(0);
        double last = state.keyframes().stream().mapToDouble(Keyframe::time).max().orElse(0);
        if (!(state.time() >= first && state.time() <= last)) {
            return "time is " + Words.number(state.time()) + " s: the current time lies within the keyframes' times, "
                    + Words.number(first) + " to " + Words.number(last) + " s";
        }
        Placement placement = new Placement(track.area(), "keyframes");
        String refused = track.restore(state.keyframes(), placement);
        if (refused.isEmpty()) {
            grab.end();
            refusal = placement.note(); // a centre moved in is said, as a refusal is, until the next action
            selected = state.selected();
            if (animation.scheme() != state.scheme()) {
                animation.toggleScheme();
            }
            if (animation.playback().isPlaying() != state.playing()) {
                animation.playback().toggle();
            }
            animation.playback().seek(state.time());
            animation.rebuild();
        }
        return refused;
    }

    /** The last action's refusal, if any, is out of date: a new action began. */
    void clearMessage() {
        refusal = "";
    }

    void refuse(String why) {
        refusal = why;
    }

    /** The refusal, if any; else what the user's keyframes call for; else "". */
    String message() {
        if (!refusal.isEmpty()) {
            return refusal;
        }
        if (track.size() == 0) {
            return "click to add keyframes";
        }
        if (track.size() == 1) {
            return "one keyframe stands still: click to add another";
        }
        int under = selected >= 0 ? track.under(selected, AnimationModel.STACKED) : -1;
        return under < 0 ? "" : "keyframe " + selected + " is on keyframe " + under
                + ": drag it off, or type a digit to select either";
    }

    /** A press on empty space: a new keyframe there, selected, or the reason why not. */
    void add(double x, double y) {
        refusal = track.add(x, y);
        if (refusal.isEmpty()) {
            animation.rebuild();
            select(track.size() - 1);
        }
    }

    /** A typed key; the upper case of a key with no upper-case meaning of its own acts as the lower case. */
    void key(char typed) {
        refusal = "";
        char key = typed == 'A' ? typed : Character.toLowerCase(typed);
        switch (key) {
            case ' ' -> playOrPause();
            case 'g' -> animation.toggleScheme();
            case '+', '=' -> edit(() -> track.resize(selected, AnimationModel.RADIUS_STEP));
            case '-' -> edit(() -> track.resize(selected, -AnimationModel.RADIUS_STEP));
            case 'c' -> edit(() -> {
                track.recolour(selected);
                return "";
            });
            case 'a' -> edit(() -> {
                track.turn(selected, AnimationModel.ANGLE_STEP);
                return "";
            });
            case 'A' -> edit(() -> {
                track.turn(selected, -AnimationModel.ANGLE_STEP);
                return "";
            });
            case '[' -> edit(() -> track.retime(selected, -1));
            case ']' -> edit(() -> track.retime(selected, 1));
            case '\b', '\u007f' -> edit(this::deleteSelected);
            default -> {
                if (key >= '0' && key <= '9') {
                    selectByNumber(key - '0');
                }
            }
        }
    }

    /** Keyframe {@code index} was pressed or added: it is the one keys edit. */
    void select(int index) {
        selected = index;
        followSelection();
    }

    /** After keyframe {@code index} moved: the blend and path anew. */
    void changed() {
        animation.rebuild();
        followSelection();
    }

    /** A key that changes the selected keyframe: refused without one, or by the track's rules ("" when done). */
    private void edit(Supplier<String> change) {
        if (selected < 0) {
            refusal = track.size() == 0 ? "click to add a keyframe first"
                    : "select a keyframe first: click its disk or type its number";
            return;
        }
        refusal = change.get();
        changed();
    }

    private void playOrPause() {
        if (track.size() == 0 && !animation.playback().isPlaying()) {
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
                    : track.size() == 1 ? "no keyframe " + number + ": there is only keyframe 0"
                    : "no keyframe " + number + ": they are numbered 0 to " + (track.size() - 1);
            return;
        }
        grab.end(); // a drag goes on moving the keyframe it grabbed, or nothing
        select(number);
    }

    private void followSelection() {
        if (!animation.playback().isPlaying() && selected >= 0) {
            animation.playback().seek(track.get(selected).time());
        }
    }
}
