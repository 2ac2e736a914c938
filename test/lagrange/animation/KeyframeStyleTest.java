package lagrange.animation;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.HashSet;
import java.util.List;
import java.util.Set;
import org.junit.jupiter.api.Test;

class KeyframeStyleTest {

    private static List<Double> colour(Keyframe keyframe) {
        return List.of(keyframe.red(), keyframe.green(), keyframe.blue());
    }

    @Test
    void newKeyframesVaryColourRadiusAndAngle() {
        Keyframe first = KeyframeStyle.newKeyframe(0, 0, 10, 20);
        Keyframe second = KeyframeStyle.newKeyframe(1, 1, 30, 40);
        assertEquals(new Keyframe(0, 10, 20, 20, first.red(), first.green(), first.blue(), 0), first);
        assertEquals(32, second.radius());
        assertEquals(Math.PI / 4, second.angle());
        assertNotEquals(colour(first), colour(second));
        assertEquals(colour(first), colour(KeyframeStyle.newKeyframe(KeyframeStyle.paletteSize(), 5, 0, 0)));
        assertThrows(IllegalArgumentException.class, () -> KeyframeStyle.newKeyframe(-1, 0, 0, 0));
    }

    @Test
    void recolouringCyclesThroughThePalette() {
        assertEquals(5, KeyframeStyle.paletteSize(), "red, orange, teal, blue, purple");
        Keyframe keyframe = KeyframeStyle.newKeyframe(0, 0, 10, 20);
        Set<List<Double>> seen = new HashSet<>();
        for (int i = 0; i < KeyframeStyle.paletteSize(); i++) {
            seen.add(colour(keyframe));
            keyframe = KeyframeStyle.recoloured(keyframe);
        }
        assertEquals(KeyframeStyle.paletteSize(), seen.size(), "every colour once");
        assertEquals(KeyframeStyle.newKeyframe(0, 0, 10, 20), keyframe, "back to the start, nothing else changed");
    }

    @Test
    void aColourOutsideThePaletteRecoloursToTheFirst() {
        Keyframe grey = new Keyframe(0, 0, 0, 20, 128, 128, 128, 0);
        assertEquals(colour(KeyframeStyle.newKeyframe(0, 0, 0, 0)), colour(KeyframeStyle.recoloured(grey)));
    }
}
