package lagrange.animation;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class PathSamplesTest {

    private static final double[] THREE = {0, 1, 2};

    @Test
    void arraysOfOtherLengthsAreRefusedNamingTheLengths() {
        IllegalArgumentException shortXs = assertThrows(IllegalArgumentException.class,
                () -> new PathSamples(THREE, new double[2], new double[3]));
        assertTrue(shortXs.getMessage().contains("3, 2 and 3 entries"), shortXs.getMessage());
        IllegalArgumentException shortYs = assertThrows(IllegalArgumentException.class,
                () -> new PathSamples(THREE, new double[3], new double[4]));
        assertTrue(shortYs.getMessage().contains("3, 3 and 4 entries"), shortYs.getMessage());
        assertThrows(NullPointerException.class, () -> new PathSamples(null, THREE, THREE));
        assertThrows(NullPointerException.class, () -> new PathSamples(THREE, null, THREE));
        assertThrows(NullPointerException.class, () -> new PathSamples(THREE, THREE, null));
    }

    @Test
    void aNumberThatIsNotFiniteIsRefusedNamingItsPlace() {
        double[] bad = {0, 1, Double.NaN};
        for (int which = 0; which < 3; which++) {
            double[][] arrays = {THREE, THREE, THREE};
            arrays[which] = bad;
            IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                    () -> new PathSamples(arrays[0], arrays[1], arrays[2]));
            String name = new String[] {"times", "xs", "ys"}[which] + "[2]";
            assertTrue(e.getMessage().contains(name), name + ": " + e.getMessage());
        }
    }

    @Test
    void theSamplesReadBackAsGivenAndNoSamplesIsEmpty() {
        PathSamples path = new PathSamples(THREE, new double[] {5, 6, 7}, new double[] {8, 9, 10});
        assertEquals(3, path.size());
        assertEquals(1, path.time(1));
        assertEquals(6, path.x(1));
        assertEquals(9, path.y(1));
        assertEquals(0, PathSamples.empty().size());
        assertArrayEquals(THREE, path.times());
        assertArrayEquals(new double[] {8, 9, 10}, path.ys());
        path.times()[0] = 99;
        path.ys()[0] = 99;
        assertEquals(0, path.time(0), "copies out: the samples stay as given");
        assertEquals(8, path.y(0));
    }
}
