package lagrange;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import lagrange.Subdivision.Parametrization;
import org.junit.jupiter.api.Test;

/** The lecture's t-values, "from the edge lengths", against closed forms and against the scheme that uses them. */
class TValuesTest {

    /** Edges of 5 (a 3-4-5 triangle), a repeated click, and 13 (5-12-13). */
    private static final double[][] POINTS = {{0, 0}, {3, 4}, {3, 4}, {8, 16}};

    @Test
    void eachEdgeAddsItsStepAndARepeatedClickAddsNothing() {
        assertArrayEquals(new double[] {0, 5, 5, 18}, TValues.of(POINTS, Parametrization.CHORDAL));
        assertArrayEquals(new double[] {0, Math.sqrt(5), Math.sqrt(5), Math.sqrt(5) + Math.sqrt(13)},
                TValues.of(POINTS, Parametrization.CENTRIPETAL));
        assertArrayEquals(new double[] {0, 1, 1, 2}, TValues.of(POINTS, Parametrization.UNIFORM));
        assertArrayEquals(new double[0], TValues.of(new double[0][], Parametrization.CHORDAL));
        assertArrayEquals(new double[] {0}, TValues.of(new double[][] {{7, 7, 7}}, Parametrization.CHORDAL));
    }

    @Test
    void theSchemesFirstRoundInsertsNevillesPointAtTheMiddleOfTheseTValues() {
        double[][] points = {{100, 400}, {180, 250}, {300, 230}, {420, 380}};
        for (Parametrization parametrization : Parametrization.values()) {
            double[] t = TValues.of(points, parametrization);
            double[] weights = Neville.weights(t, (t[1] + t[2]) / 2);
            double[] middle = Subdivision.refine(points, 1, parametrization)[3];
            for (int d = 0; d < 2; d++) {
                double expected = 0;
                for (int i = 0; i < 4; i++) {
                    expected += weights[i] * points[i][d];
                }
                assertEquals(expected, middle[d], 1e-12 * Math.abs(expected), parametrization + ", coordinate " + d);
            }
        }
    }

    @Test
    void hugeCoordinatesGiveFiniteValuesOrSayWhereTheyOverflow() {
        double big = Double.MAX_VALUE / 2;
        assertArrayEquals(new double[] {0, 2 * big}, TValues.of(new double[][] {{-big}, {big}}, Parametrization.CHORDAL));
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> TValues.of(new double[][] {{-big}, {big}, {-big}}, Parametrization.CHORDAL));
        assertEquals("the CHORDAL t-value of point 2 is beyond " + Double.MAX_VALUE + ": scale the points down", e.getMessage());
    }

    @Test
    void badInputIsRefusedByName() {
        assertEquals("parametrization is null",
                assertThrows(IllegalArgumentException.class, () -> TValues.of(POINTS, null)).getMessage());
        assertEquals("points is null", assertThrows(IllegalArgumentException.class,
                () -> TValues.of(null, Parametrization.CHORDAL)).getMessage());
        assertEquals("point 1 is null", assertThrows(IllegalArgumentException.class,
                () -> TValues.of(new double[][] {{1, 2}, null}, Parametrization.CHORDAL)).getMessage());
        assertTrue(assertThrows(IllegalArgumentException.class,
                () -> TValues.of(new double[][] {{1, 2}, {1}}, Parametrization.UNIFORM)).getMessage()
                .startsWith("point 1 has 1 coordinates but point 0 has 2"));
        assertTrue(assertThrows(IllegalArgumentException.class,
                () -> TValues.of(new double[][] {{1, 2}, {1, Double.NaN}}, Parametrization.UNIFORM)).getMessage()
                .contains("point 1, coordinate 1"));
    }
}
