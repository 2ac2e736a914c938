package lagrange.animation;

import static lagrange.animation.AnimationFixtures.threeKeyframes;
import static lagrange.animation.AnimationFixtures.type;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import lagrange.mode.Area;
import org.junit.jupiter.api.Test;

class AnimationStatusTest {

    private static final Area WINDOW = Area.window(600, 600);

    private static String status(AnimationModel model) {
        return AnimationStatus.of(model, WINDOW);
    }

    @Test
    void countsReadRightFromNoneToMany() {
        AnimationModel model = new AnimationModel(600, 600);
        assertEquals("no keyframes yet   scheme: global", status(model));
        model.press(100, 100);
        assertEquals("global: one keyframe, standing still   t = 0.00 s   paused   selected: 0", status(model));
        model.press(300, 300);
        assertTrue(status(model).startsWith("global: through both keyframes   "), status(model));
        model.press(500, 100);
        assertTrue(status(model).startsWith("global: through all 3 keyframes   "), status(model));
        type(model, "g");
        assertTrue(status(model).startsWith("local: the 3 keyframes around t   "),
                status(model));
    }

    @Test
    void theStatusNamesTheSelectionOrSaysThereIsNone() {
        AnimationModel model = threeKeyframes();
        type(model, "1");
        assertTrue(status(model).endsWith("t = 1.00 s   paused   selected: 1"), status(model));
        type(model, "\b ");
        assertTrue(status(model).endsWith("playing   none selected"), status(model));
    }

    @Test
    void aSizeOrColourTheKeyframesDoNotHaveIsExplainedOnALineOfItsOwn() {
        AnimationModel model = new AnimationModel(600, 600);
        // five keyframes in a row in the palette's five colours, radius 20, 32, 20, 32, 20
        for (int k = 0; k < 5; k++) {
            model.press(60 + 120 * k, 300);
        }
        double t = 0;
        while (t < 4 && Overshoot.at(model.blend(), t).isEmpty()) {
            t += 1.0 / 64;
        }
        assertTrue(t < 4, "the quartic through them must overshoot somewhere");
        model.press(model.timeline().x(t, 0, 4), model.timeline().y());
        model.release();
        String[] lines = status(model).split("\n");
        assertEquals(2, lines.length, status(model));
        assertTrue(lines[1].matches("(size|colour|size and colour) overshoots? the keyframes: "
                + "a global polynomial does that; press g for local"), lines[1]);
        type(model, "2");
        assertTrue(!status(model).contains("\n"), "at a keyframe nothing overshoots: " + status(model));
    }

    @Test
    void theDiskOffTheWindowIsSaid() {
        AnimationModel model = new AnimationModel(600, 600);
        model.press(100, 100);
        assertTrue(!AnimationStatus.of(model, WINDOW).contains("off the window"), AnimationStatus.of(model, WINDOW));
        Area right = new Area(200, 200, 599, 599);
        assertTrue(AnimationStatus.of(model, right).endsWith("\nthe disk is off the window: "
                + "a global polynomial does that; press g for local"), AnimationStatus.of(model, right));
    }
}
