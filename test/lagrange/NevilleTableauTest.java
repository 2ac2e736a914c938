package lagrange;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/** Issue 11: Neville's tableau, every entry the polynomial through one run of constraints. */
class NevilleTableauTest {

    private static final double[] LECTURE_TS = {10, 100, 200, 400, 590};
    private static final double[] LECTURE_PS = {500, 300, 200, 400, 300};

    @Test
    void theLecturesThreePointExample() {
        double[][] tableau = Neville.tableau(new double[] {0, 1, 3}, new double[] {1, 5, 2}, 2);
        assertArrayEquals(new double[] {1, 5, 2}, tableau[0], 0);
        // G = P01(2) = 1 + 2 (5 - 1)
        assertEquals(9, tableau[1][0], 0);
        // B = P12(2) = 5 + (2 - 1)/(3 - 1) (2 - 5)
        assertEquals(3.5, tableau[1][1], 0);
        // R = P012(2) = ((3 - 2) G + (2 - 0) B) / (3 - 0)
        assertEquals(16.0 / 3, tableau[2][0], Math.ulp(16.0 / 3));
        assertEquals(3, tableau.length);
        assertEquals(1, tableau[2].length);
    }

    @ParameterizedTest(name = "t = {0}")
    @CsvSource({"433", "0", "55.5", "300", "599", "-250", "900"})
    void everyEntryIsThePolynomialThroughItsRun(double t) {
        double[][] tableau = Neville.tableau(LECTURE_TS, LECTURE_PS, t);
        int n = LECTURE_TS.length;
        assertEquals(n, tableau.length);
        for (int j = 0; j < n; j++) {
            assertEquals(n - j, tableau[j].length, "row " + j);
            for (int i = 0; i < n - j; i++) {
                double[] ts = Arrays.copyOfRange(LECTURE_TS, i, i + j + 1);
                double[] ps = Arrays.copyOfRange(LECTURE_PS, i, i + j + 1);
                // the closed (Lagrange) form of the run's polynomial, in exact rationals
                double expected = NevilleExact.exactValue(ts, ps, t);
                double tolerance = NevilleExact.RELATIVE * NevilleExact.termMagnitude(ts, ps, t);
                assertEquals(expected, tableau[j][i], tolerance, "tableau[" + j + "][" + i + "]");
            }
        }
    }

    @Test
    void theApexIsTheValueOfBothMethodsToTheLastBit() {
        for (double t = -50; t <= 650; t += 12.5) {
            double apex = Neville.tableau(LECTURE_TS, LECTURE_PS, t)[LECTURE_TS.length - 1][0];
            assertEquals(Neville.iterative(LECTURE_TS, LECTURE_PS, t), apex, 0);
            assertEquals(Neville.recursive(LECTURE_TS, LECTURE_PS, t), apex, 0);
        }
    }

    @Test
    void atANodeEveryRunThroughItIsExactlyItsValue() {
        for (int k = 0; k < LECTURE_TS.length; k++) {
            double[][] tableau = Neville.tableau(LECTURE_TS, LECTURE_PS, LECTURE_TS[k]);
            for (int j = 0; j < tableau.length; j++) {
                for (int i = Math.max(0, k - j); i <= Math.min(k, tableau[j].length - 1); i++) {
                    assertEquals(LECTURE_PS[k], tableau[j][i], 0, "tableau[" + j + "][" + i + "] at ts[" + k + "]");
                }
            }
        }
    }

    @Test
    void oneConstraintIsATableauOfOneEntry() {
        double[][] tableau = Neville.tableau(new double[] {3}, new double[] {7}, -40);
        assertEquals(1, tableau.length);
        assertArrayEquals(new double[] {7}, tableau[0], 0);
    }

    @Test
    void inputsAreNeverModifiedNorShared() {
        double[] ts = LECTURE_TS.clone();
        double[] ps = LECTURE_PS.clone();
        double[][] tableau = Neville.tableau(ts, ps, 433);
        assertNotSame(ps, tableau[0]);
        tableau[0][0] = -1;
        assertArrayEquals(LECTURE_TS, ts, 0);
        assertArrayEquals(LECTURE_PS, ps, 0);
    }

    @ParameterizedTest(name = "{0}")
    @CsvSource(delimiter = ';', value = {
        "empty; ; ; 0; ts (the nodes) is empty",
        "lengths differ; 1 2 3; 1 2; 0; 3 nodes but ps has 2",
        "NaN node; 1 NaN 3; 1 2 3; 0; ts[1] is NaN",
        "equal nodes; 1 2 3 2; 1 2 3 4; 0; ts[1] and ts[3] are equal",
        "infinite value; 1 2 3; 1 2 -Infinity; 0; ps[2] is -Infinity",
        "NaN t; 1 2 3; 1 2 3; NaN; t is NaN: it must be a finite number"
    })
    void badInputIsRefusedAsByTheOtherMethods(String problem, String nodes, String values, double t, String message) {
        double[] ts = NevilleTest.numbers(nodes);
        double[] ps = NevilleTest.numbers(values);
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> Neville.tableau(ts, ps, t));
        assertTrue(e.getMessage().contains(message), e.getMessage());
        assertEquals(assertThrows(IllegalArgumentException.class, () -> Neville.iterative(ts, ps, t)).getMessage(),
                e.getMessage());
    }

    @Test
    void nullArraysAreRefused() {
        assertThrows(IllegalArgumentException.class, () -> Neville.tableau(null, new double[] {1}, 0));
        assertThrows(IllegalArgumentException.class, () -> Neville.tableau(new double[] {1}, null, 0));
    }

    @Test
    void nodesWhoseSpanOverflowsGiveEveryEntry() {
        // P(t) = 2 + t / MAX: every run's polynomial is that line; ts[2] - ts[0] = 2 MAX overflows
        double max = Double.MAX_VALUE;
        double[][] tableau = Neville.tableau(new double[] {-max, 0, max}, new double[] {1, 2, 3}, max / 2);
        assertArrayEquals(new double[] {2.5, 2.5}, tableau[1], 0);
        assertArrayEquals(new double[] {2.5}, tableau[2], 0);
    }
}
