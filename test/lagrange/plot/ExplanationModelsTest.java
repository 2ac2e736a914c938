package lagrange.plot;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import lagrange.Neville;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.junit.jupiter.params.provider.ValueSource;
import org.junit.jupiter.api.Test;

/** The explanations' models against closed forms: the key idea's lines and blend, the recursion's calls, F's rounds, uniqueness. */
class ExplanationModelsTest {

    /** Round-off of double relative to pixel values of some hundreds. */
    private static final double ROUND_OFF = 1e-12;

    private static final double[] TS = {10, 100, 200};
    private static final double[] YS = {500, 300, 200};
    private static final double[] COLUMNS = columns(600);

    private static double[] columns(int n) {
        double[] columns = new double[n];
        Arrays.setAll(columns, x -> x);
        return columns;
    }

    /**
     * G(t) = 500 - (t - 10) 20/9, B(t) = 300 - (t - 100), f(t) = (t - 10)/190, and R(t) = G + f (B - G),
     * the parabola through the three points.
     */
    @ParameterizedTest
    @ValueSource(doubles = {0, 10, 55, 100, 150, 200, 300, 599})
    void theKeyIdeasLinesAndBlendFollowTheClosedForms(double t) {
        KeyIdea idea = new KeyIdea(TS, YS, COLUMNS);
        double g = 500 - (t - 10) * 20 / 9;
        double b = 300 - (t - 100);
        double f = (t - 10) / 190;
        assertEquals(g, idea.g(t), ROUND_OFF * 1000);
        assertEquals(b, idea.b(t), ROUND_OFF * 1000);
        assertEquals(f, idea.f(t), ROUND_OFF);
        assertEquals(g + f * (b - g), idea.r(t), ROUND_OFF * 1000);
        assertEquals(Neville.iterative(TS, YS, t), idea.r(t), ROUND_OFF * 1000, "R is the parabola through the three");
        int x = (int) t;
        assertEquals(idea.g(x), idea.curveG()[x]);
        assertEquals(idea.b(x), idea.curveB()[x]);
        assertEquals(idea.r(x), idea.curveR()[x]);
    }

    @Test
    void rPassesThroughTheThreePointsAndFIsZeroThenOne() {
        KeyIdea idea = new KeyIdea(TS, YS, COLUMNS);
        assertEquals(0, idea.f(10));
        assertEquals(1, idea.f(200));
        for (int i = 0; i < 3; i++) {
            assertEquals(YS[i], idea.r(TS[i]), ROUND_OFF * YS[i], "R(t" + i + ") = P" + i);
        }
        assertEquals(500, idea.r(10), 0, "f(t0) = 0: exactly G(t0) = P0");
        assertEquals(300, idea.r(100), 0, "G(t1) = B(t1) = P1: exactly");
        assertEquals(500, idea.g(10), 0);
        assertEquals(300, idea.g(100), 0);
        assertEquals(300, idea.b(100), 0);
        assertEquals(200, idea.b(200), 0);
    }

    @Test
    void theKeyIdeasTextsHaveItsNumbers() {
        KeyIdea idea = new KeyIdea(TS, YS, COLUMNS);
        assertEquals("f(t*) = (t* - t0)/(t2 - t0) = 1.526", idea.fAt(300));
        assertEquals("at t* = 105: G = 288.9, B = 295, f = (105 - 10)/(200 - 10) = 0.5, R = 291.9",
                idea.lines(105).get(3));
        assertTrue(idea.lines(105).get(0).startsWith("G(t) = P(t, t0, P0, t1, P1)"));
        assertTrue(idea.lines(105).get(1).startsWith("B(t) = P(t, t1, P1, t2, P2)"));
        assertTrue(idea.lines(105).get(2).startsWith("R(t) = G(t) + f(t) (B(t) - G(t))"));
        assertThrows(IllegalArgumentException.class, () -> new KeyIdea(new double[] {1, 2}, new double[] {1, 2}, COLUMNS));
        assertThrows(IllegalArgumentException.class,
                () -> new KeyIdea(TS, new double[] {1, 2}, COLUMNS), "three values for three nodes");
    }

    /** n constraints: f(0, t, n-1) makes 2^n - 1 calls, 2^(n-1-k) at level k, and gives Neville.recursive to the bit. */
    @ParameterizedTest
    @ValueSource(ints = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10})
    void theRecursionMakesTwoToTheNMinusOneCalls(int n) {
        double[] ts = new double[n];
        double[] ys = new double[n];
        for (int i = 0; i < n; i++) {
            ts[i] = 10 + 60 * i;
            ys[i] = 300 + 150 * Math.sin(i);
        }
        RecursionTrace trace = new RecursionTrace(ts, ys, 287.5);
        assertEquals((1 << n) - 1, trace.calls());
        assertEquals(n, trace.n());
        for (int level = 0; level < n; level++) {
            assertEquals(1 << (n - 1 - level), trace.callsAtLevel(level), "level " + level);
        }
        assertEquals(Double.doubleToLongBits(Neville.recursive(ts, ys, 287.5)), Double.doubleToLongBits(trace.value()));
    }

    @Test
    void theRecursionsLinesSayWhatItCounted() {
        RecursionTrace trace = new RecursionTrace(new double[] {10, 100, 200, 400, 590},
                new double[] {500, 300, 200, 400, 300}, 300);
        assertEquals(5, RecursionTrace.CODE.size());
        assertEquals("  return lerp(f(i,t,j-1), f(i+1,t,j), s); // linear combination", RecursionTrace.CODE.get(3));
        assertEquals("at t* = 300: f(0, t*, 4) = " + ShortNumbers.decimal(trace.value())
                + " after 31 calls of f, counted as they ran: 2^5 - 1", trace.lines().get(0));
        assertEquals("calls by level j - i: 4: 1, 3: 2, 2: 4, 1: 8, 0: 16", trace.lines().get(1));
        assertEquals("the pyramid has 15 entries: the recursion computes most of them again and again", trace.lines().get(2));
        RecursionTrace one = new RecursionTrace(new double[] {10}, new double[] {500}, 300);
        assertTrue(one.lines().get(0).contains("after 1 call of f"), one.lines().get(0));
        assertEquals(500, one.value());
        assertThrows(IllegalArgumentException.class, () -> new RecursionTrace(new double[] {1, 1}, new double[] {1, 2}, 0));
    }

    /** After round j, F is the pyramid's left edge up to level j, then level j: tableau[i][0] for i < j, tableau[j][i-j] after. */
    @ParameterizedTest
    @CsvSource({"1, 300", "2, 150.5", "5, 300", "5, 10", "7, 333.25", "10, 77"})
    void theRoundsOfFAreThePyramidsDiagonals(int n, double t) {
        double[] ts = new double[n];
        double[] ys = new double[n];
        for (int i = 0; i < n; i++) {
            ts[i] = 10 + 63 * i;
            ys[i] = 300 + 170 * Math.cos(1.7 * i);
        }
        IterationTrace trace = new IterationTrace(ts, ys, t);
        double[][] tableau = Neville.tableau(ts, ys, t);
        assertEquals(n, trace.n());
        for (int j = 0; j < n; j++) {
            double[] expected = new double[n];
            for (int i = 0; i < n; i++) {
                expected[i] = i < j ? tableau[i][0] : tableau[j][i - j];
            }
            assertArrayEquals(expected, trace.afterRound(j), 0, "F after round " + j);
        }
        assertEquals(Double.doubleToLongBits(Neville.iterative(ts, ys, t)), Double.doubleToLongBits(trace.value()));
        trace.afterRound(0)[0] = Double.NaN;
        assertEquals(ys[0], trace.afterRound(0)[0], "a copy");
    }

    @Test
    void theIterationsLinesListFAfterEachRound() {
        IterationTrace trace = new IterationTrace(new double[] {0, 100}, new double[] {100, 300}, 50);
        assertEquals(java.util.List.of("at t* = 50, F after round j (F[i], i >= j: the polynomial through i-j..i):",
                "j = 0 (Y):  100  300", "j = 1:  100  200", "F[1] = 200 = P(t*)"), trace.lines());
        assertEquals(7, IterationTrace.CODE.size());
        assertThrows(IllegalArgumentException.class, () -> new IterationTrace(new double[] {1, 1}, new double[] {1, 2}, 0));
    }

    /** The lecture's five points at all 600 columns: the two forms agree to the bit, the weighted sum and the weights to round-off. */
    @Test
    void uniquenessComputesItsNumbers() {
        double[] ts = {10, 100, 200, 400, 590};
        double[] ys = {500, 300, 200, 400, 300};
        Uniqueness check = new Uniqueness(ts, ys, COLUMNS);
        assertEquals(600, check.samples());
        assertEquals(0, check.differing());
        double largestSum = 0;
        double largestWeights = 0;
        double largestValue = 0;
        for (double t : COLUMNS) {
            double[] w = Neville.weights(ts, t);
            double weighted = 0;
            double sum = 0;
            for (int i = 0; i < w.length; i++) {
                weighted += w[i] * ys[i];
                sum += w[i];
            }
            largestSum = Math.max(largestSum, Math.abs(weighted - Neville.recursive(ts, ys, t)));
            largestWeights = Math.max(largestWeights, Math.abs(sum - 1));
            largestValue = Math.max(largestValue, Math.abs(Neville.recursive(ts, ys, t)));
        }
        assertEquals(largestSum, check.largestSumDifference());
        assertEquals(largestWeights, check.largestWeightError());
        assertTrue(largestSum > 0 && largestSum < ROUND_OFF * largestValue * 100, "round-off, not zero: " + largestSum);
        assertTrue(largestWeights > 0 && largestWeights < 1e-14, "round-off: " + largestWeights);
        assertEquals("recursive f(0,t,n-1) and iterative F[n-1] at all 600 plotted samples: 0 differ in any bit",
                check.lines().get(1));
        assertEquals("the weighted sum w0(t) y0 + w1(t) y1 + ...: largest difference from them "
                + ShortNumbers.decimal(largestSum) + " (round-off)", check.lines().get(2));
        assertEquals("the weights sum to 1: largest |w0(t) + w1(t) + ... - 1| = " + ShortNumbers.decimal(largestWeights),
                check.lines().get(3));
    }

    /** The checks count what differs: fed one sample off by one bit, and one far off, they say so. */
    @Test
    void uniquenessCountsTheSamplesThatDiffer() {
        double[] ts = {0, 100};
        double[] ys = {100, 300};
        double[] columns = {0, 50, 100};
        double[] values = {100, 200, 300};
        double[] offByOneBit = {100, Math.nextUp(200.0), 300};
        Uniqueness one = new Uniqueness(ts, ys, columns, values, offByOneBit);
        assertEquals(1, one.differing());
        assertEquals("recursive f(0,t,n-1) and iterative F[n-1] at all 3 plotted samples: 1 differs in any bit",
                one.lines().get(1));
        Uniqueness far = new Uniqueness(ts, ys, columns, new double[] {100, 207, 300}, new double[] {99, 207, 300});
        assertEquals(1, far.differing(), "only the first sample differs");
        assertEquals(7, far.largestSumDifference(), "the weighted sum is 200 at t = 50, the samples said 207");
    }

    /** One constant point: the weights are 1 exactly, every form gives the constant. */
    @Test
    void uniquenessOfOnePointIsExact() {
        Uniqueness check = new Uniqueness(new double[] {300}, new double[] {250}, columns(3));
        assertEquals(3, check.samples());
        assertEquals(0, check.differing());
        assertEquals(0, check.largestSumDifference());
        assertEquals(0, check.largestWeightError());
    }
}
