package lagrange.animation;

import java.util.List;

/** What the animation model's tests start from, and how they type. */
final class AnimationFixtures {

    /** Where the mouse is when a key is typed: the model ignores it for keys. */
    static final double MOUSE = 300;

    private AnimationFixtures() {
    }

    /** Presses on empty space at (100, 100), (300, 400), (500, 150): keyframes at 0, 1, 2 s, the last selected. */
    static AnimationModel threeKeyframes() {
        AnimationModel model = new AnimationModel(600, 600);
        model.press(100, 100);
        model.release();
        model.press(300, 400);
        model.release();
        model.press(500, 150);
        model.release();
        return model;
    }

    static void type(AnimationModel model, String keys) {
        for (char key : keys.toCharArray()) {
            model.key(key, MOUSE, MOUSE);
        }
    }

    static List<Double> times(AnimationModel model) {
        return model.keyframes().stream().map(Keyframe::time).toList();
    }
}
