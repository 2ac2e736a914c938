package lagrange.animation;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.junit.jupiter.params.provider.ValueSource;

class KeyframeTest {

    private static final Keyframe SAMPLE = new Keyframe(1, 2, 3, 4, 5, 6, 7, 8);

    @ParameterizedTest
    @ValueSource(ints = {0, 1, 2, 3, 4, 5, 6, 7})
    void refusesANonFiniteNumberAndNamesIt(int which) {
        String[] names = {"time", "x", "y", "radius", "red", "green", "blue", "angle"};
        double[] numbers = {1, 2, 3, 4, 5, 6, 7, 8};
        for (double bad : new double[] {Double.NaN, Double.POSITIVE_INFINITY, Double.NEGATIVE_INFINITY}) {
            numbers[which] = bad;
            IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> new Keyframe(
                    numbers[0], numbers[1], numbers[2], numbers[3], numbers[4], numbers[5], numbers[6], numbers[7]));
            assertTrue(e.getMessage().startsWith(names[which] + " is "), e.getMessage());
        }
    }

    @Test
    void aBlendedPoseMayOvershootTheUserRanges() {
        Keyframe overshoot = new Keyframe(0, 0, 0, -5, -31, 287, 100, 0);
        assertEquals(-5, overshoot.radius());
        assertEquals(287, overshoot.green());
    }

    @ParameterizedTest
    @CsvSource({
        "0,   10,  10,  10, radius",
        "-1,  10,  10,  10, radius",
        "20,  -1,  10,  10, red",
        "20,  10, 256,  10, green",
        "20,  10,  10, 255.5, blue",
    })
    void userMadeRefusesWhatAUserCannotMake(double radius, double red, double green, double blue, String name) {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> Keyframe.userMade(0, 0, 0, radius, red, green, blue, 0));
        assertTrue(e.getMessage().startsWith(name + " is "), e.getMessage());
    }

    @Test
    void userMadeAcceptsTheEndsOfTheChannelRange() {
        Keyframe made = Keyframe.userMade(0, 1, 2, 0.5, 0, 255, 0, 0);
        assertEquals(new Keyframe(0, 1, 2, 0.5, 0, 255, 0, 0), made);
    }

    @Test
    void clampedKeepsRadiusAtLeastZeroAndChannelsIn0To255() {
        Keyframe clamped = new Keyframe(1, 2, 3, -5.125, -31.875, 286.875, 100, 7).clamped();
        assertEquals(new Keyframe(1, 2, 3, 0, 0, 255, 100, 7), clamped);
        assertEquals(SAMPLE, SAMPLE.clamped(), "a drawable pose is left as it is");
    }

    @Test
    void attributesComeInTheOrderOfTheEnumAndRoundTrip() {
        assertArrayEquals(new double[] {2, 3, 4, 5, 6, 7, 8}, SAMPLE.attributes());
        for (Keyframe.Attribute attribute : Keyframe.Attribute.values()) {
            assertEquals(SAMPLE.attributes()[attribute.ordinal()], attribute.of(SAMPLE));
        }
        assertEquals(SAMPLE, Keyframe.of(1, SAMPLE.attributes()));
        assertThrows(IllegalArgumentException.class, () -> Keyframe.of(1, new double[6]));
    }

    @Test
    void withersChangeOneThing() {
        assertEquals(new Keyframe(9, 2, 3, 4, 5, 6, 7, 8), SAMPLE.withTime(9));
        assertEquals(new Keyframe(1, 9, 10, 4, 5, 6, 7, 8), SAMPLE.withPosition(9, 10));
        assertEquals(new Keyframe(1, 2, 3, 9, 5, 6, 7, 8), SAMPLE.withRadius(9));
        assertEquals(new Keyframe(1, 2, 3, 4, 9, 10, 11, 8), SAMPLE.withColor(9, 10, 11));
        assertEquals(new Keyframe(1, 2, 3, 4, 5, 6, 7, 9), SAMPLE.withAngle(9));
    }

    @Test
    void containsTheDiskWithItsBorder() {
        Keyframe disk = new Keyframe(0, 100, 100, 20, 0, 0, 0, 0);
        assertTrue(disk.contains(100, 100));
        assertTrue(disk.contains(112, 116), "distance 20, on the border (3-4-5 triangle)");
        assertFalse(disk.contains(112, 116.5));
    }

    @Test
    void degreesAreTheAngleAsTheWindowShowsIt() {
        Keyframe turned = Keyframe.userMade(0, 0, 0, 10, 0, 0, 0, Math.PI / 12);
        assertEquals(15, turned.degrees(), 1e-12, "one press of a");
        assertEquals(-90, turned.withAngle(-Math.PI / 2).degrees(), 1e-12);
    }
}
