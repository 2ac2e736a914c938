package lagrange.animation;

import static lagrange.animation.AnimationFixtures.type;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertNotSame;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import lagrange.animation.KeyframeBlend.Scheme;
import org.junit.jupiter.api.Test;

/** 'g' and the lecture's lack of local control. */
class AnimationSchemesTest {

    @Test
    void gTogglesTheSchemeAndRebuildsThePathOnlyOnEdits() {
        AnimationModel model = new AnimationModel(600, 600);
        double[][] clicks = {{50, 300}, {150, 100}, {250, 450}, {350, 100}, {450, 450}, {550, 300}};
        for (double[] click : clicks) {
            model.press(click[0], click[1]);
            model.release();
        }
        PathSamples global = model.path();
        type(model, " ");
        model.advance(0.4);
        assertSame(global, model.path(), "not rebuilt per frame");
        type(model, "g");
        assertEquals(Scheme.LOCAL, model.scheme());
        assertNotSame(global, model.path());
        // at 0.5 s, halfway through the first interval, the two schemes differ
        int half = (AnimationModel.PATH_SAMPLES - 1) / 10;
        assertNotEquals(global.y(half), model.path().y(half));
        assertEquals(model.blend().poseAt(model.path().time(half)).orElseThrow().y(), model.path().y(half));
        type(model, "g");
        assertEquals(Scheme.GLOBAL, model.scheme());
    }

    /**
     * The lecture's "lack of local control": moving keyframe 1 of 7 changes the global path
     * everywhere, but the local path only where keyframe 1 is among the 4 around t (before 3 s).
     */
    @Test
    void movingOneKeyframeChangesTheLocalPathOnlyNearItAndTheGlobalPathEverywhere() {
        for (Scheme scheme : Scheme.values()) {
            AnimationModel model = new AnimationModel(600, 600);
            for (int k = 0; k < 7; k++) {
                model.press(50 + 80 * k, k % 2 == 0 ? 200 : 400);
                model.release();
            }
            if (scheme == Scheme.LOCAL) {
                type(model, "g");
            }
            PathSamples before = model.path();
            model.press(130, 400);
            model.drag(130, 300);
            model.release();
            PathSamples after = model.path();
            int changedAfterThree = 0;
            for (int i = 0; i < after.size(); i++) {
                if (after.time(i) > 3 && after.y(i) != before.y(i)) {
                    changedAfterThree++;
                }
            }
            if (scheme == Scheme.LOCAL) {
                assertEquals(0, changedAfterThree, "local: nothing after 3 s moves");
            } else {
                assertTrue(changedAfterThree > 0, "global: the path moves after 3 s too");
            }
            assertNotEquals(before.y(AnimationModel.PATH_SAMPLES / 8), after.y(AnimationModel.PATH_SAMPLES / 8),
                    "both move near keyframe 1");
        }
    }
}
