package lagrange;

import static lagrange.NevilleExact.MAX;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import lagrange.Neville.Method;
import org.junit.jupiter.api.Test;

/**
 * Issue 9 section 2, the refusals: a value, a tableau entry or a weight beyond the double range is
 * refused by an IllegalArgumentException that names it and says that it overflows, and what lies
 * within the range is still answered.
 */
class NevilleOverflowRefusalTest {

    private static final String OVERFLOWS = "overflows the double range";

    @Test
    void theLineBetweenOppositeLargestValuesIsZeroHalfway() {
        // P(t) = MAX - 2 MAX t: its difference p1 - p0 = -2 MAX overflows, the value does not
        assertEquals(0, Neville.lerp(0.5, 0, MAX, 1, -MAX), 0);
        assertEquals(MAX / 2, Neville.lerp(0.25, 0, MAX, 1, -MAX), 0);
        assertEquals(-MAX, Neville.lerp(1, 0, MAX, 1, -MAX), 0);
        assertOverflows(() -> Neville.lerp(3, 0, MAX, 1, -MAX), "P(t) at t = 3.0");
    }

    @Test
    void aTableauEntryBeyondTheDoubleRangeIsNamed() {
        // the apex is -MAX/2, but P12(1/2) = -2 MAX cannot be answered as a double
        assertOverflows(() -> Neville.tableau(new double[] {0, 1, 2}, new double[] {MAX, -MAX, MAX}, 0.5),
                "tableau[1][1], the polynomial through constraints 1..2");
    }

    @Test
    void aValueBeyondTheDoubleRangeIsRefusedSayingSo() {
        double[] ts = {0, 1, 2};
        double[] ps = {1, 5, 2};
        // p(t) = 1 + 4t - 7/2 t (t - 1) is about -3.5e400 at t = 1e200
        assertOverflows(() -> Neville.recursive(ts, ps, 1e200), "P(t) at t = 1.0E200");
        assertOverflows(() -> Neville.iterative(ts, ps, 1e200), "P(t) at t = 1.0E200");
        assertOverflows(() -> Neville.tableau(ts, ps, 1e200), "tableau[2][0], the polynomial through constraints 0..2");
        for (Method method : Method.values()) {
            assertOverflows(() -> Neville.sample(method, ts, ps, new double[] {0, 1e200}, new double[2]),
                    "P(t) at t = 1.0E200");
        }
        // the weights, about t^2 / 2 = 5e399
        assertOverflows(() -> Neville.weights(ts, 1e200), "w[0] at t = 1.0E200");
        // and the nodes 1e-300 apart far from t: about -3.5 (t / 1e-300)^2
        assertOverflows(() -> Neville.iterative(new double[] {0, 1e-300, 2e-300}, ps, 1), "P(t) at t = 1.0");
        assertOverflows(() -> Neville.recursive(new double[] {0, 1e-300, 2e-300}, ps, 1), "P(t) at t = 1.0");
    }

    private static void assertOverflows(Runnable call, String subject) {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, call::run);
        assertTrue(e.getMessage().contains(subject) && e.getMessage().contains(OVERFLOWS), e.getMessage());
    }
}
