package lagrange.samples;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import lagrange.Neville.Method;
import lagrange.mode.Area;
import org.junit.jupiter.api.Test;

/** The mode driven by keys and drags, as a user would: what each changes, and what is refused. */
class FunctionSamplesTest {

    private final FunctionSamples mode = new FunctionSamples(new Area(10, 122, 590, 524));

    /** Where sample i is drawn. */
    private double[] at(int i) {
        SampledPolynomial p = mode.polynomial();
        return new double[] {mode.frame().pixelX(p.node(i)), mode.frame().pixelY(mode.function(), p.datum(i))};
    }

    @Test
    void itStartsAtRungesElevenEquispacedNodes() {
        assertEquals("function samples", mode.name());
        assertEquals("Runge, 11 equispaced nodes: max error 1.92, Lebesgue 29.9", mode.status());
        assertEquals(Method.ITERATIVE, mode.method());
        assertEquals("", mode.message());
        assertEquals(2, mode.help().split("\n").length);
    }

    @Test
    void cTogglesChebyshevsNodes() {
        mode.key('c', 0, 0);
        assertEquals("Runge, 11 Chebyshev nodes: max error 0.109, Lebesgue 2.49", mode.status());
        mode.key('C', 0, 0);
        assertEquals(NodeSet.EQUISPACED, mode.nodeSet());
    }

    @Test
    void fCyclesTheFunctions() {
        List<SampledFunction> seen = new java.util.ArrayList<>();
        for (int k = 0; k < 4; k++) {
            seen.add(mode.function());
            mode.key('f', 0, 0);
        }
        assertEquals(List.of(SampledFunction.values()), seen);
        assertEquals(SampledFunction.RUNGE, mode.function());
        mode.key('f', 0, 0);
        assertTrue(mode.status().startsWith("|x|, 11 equispaced nodes: max error "), mode.status());
    }

    @Test
    void commaAndDotChangeNWithinTwoToForty() {
        mode.key('.', 0, 0);
        assertEquals(12, mode.n());
        assertEquals(12, mode.polynomial().n());
        for (int k = 0; k < 40; k++) {
            mode.key(',', 0, 0);
        }
        assertEquals(FunctionSamples.MIN_NODES, mode.n());
        assertTrue(mode.message().startsWith("at least 2 nodes"), mode.message());
        for (int k = 0; k < 40; k++) {
            mode.key('.', 0, 0);
        }
        assertEquals(FunctionSamples.MAX_NODES, mode.n());
        assertEquals("at most 40 nodes here", mode.message());
        mode.key('x', 0, 0);
        assertEquals("", mode.message(), "the next key clears it");
    }

    @Test
    void theRecursionIsRefusedAboveItsLimitAndLeftWhenNGrowsPastIt() {
        mode.key('r', 0, 0);
        assertEquals(Method.RECURSIVE, mode.method());
        assertEquals("", mode.message());
        mode.key('.', 0, 0);
        assertEquals(Method.RECURSIVE, mode.method(), "12 nodes: still recursive");
        mode.key('.', 0, 0);
        assertEquals(Method.ITERATIVE, mode.method());
        assertEquals("the recursion makes 2^13 - 1 calls a sample for 13 nodes; it draws at most 12: iterative now",
                mode.message());
        mode.key('R', 0, 0);
        assertEquals(Method.ITERATIVE, mode.method());
        assertTrue(mode.message().endsWith("it draws at most 12: staying iterative"), mode.message());
        mode.key(',', 0, 0);
        mode.key('R', 0, 0);
        assertEquals(Method.RECURSIVE, mode.method());
        mode.key('I', 0, 0);
        assertEquals(Method.ITERATIVE, mode.method());
    }

    /** Both methods draw the same polynomial, to the bit. */
    @Test
    void recursiveAndIterativeDrawTheSameCurve() {
        double[] iterative = mode.polynomial().curve().clone();
        mode.key('r', 0, 0);
        assertTrue(java.util.Arrays.equals(iterative, mode.polynomial().curve()));
    }

    @Test
    void aDraggedSampleGetsAnOffsetAndThePolynomialFollows() {
        double[] sample = at(5); // x = 0, f = 1
        double before = mode.polynomial().maxError();
        mode.press(sample[0] + 3, sample[1] - 2);
        assertEquals(5, mode.held());
        mode.drag(sample[0] + 50, sample[1] + 38); // only the height counts
        double[] moved = at(5);
        assertEquals(sample[0], moved[0], 0);
        assertEquals(sample[1] + 40, moved[1], 1e-9);
        // 40 pixels of the panel's height, in f's units
        double units = 40 * (SampledFunction.RUNGE.high() - SampledFunction.RUNGE.low())
                / (mode.frame().bottom() - mode.frame().top());
        assertEquals(-units, mode.offset(5), 1e-12);
        assertEquals(1 - units, mode.polynomial().datum(5), 1e-12);
        assertTrue(mode.hasOffsets());
        assertNotEquals(before, mode.polynomial().maxError());
        mode.release();
        assertEquals(-1, mode.held());
        mode.drag(0, 0);
        assertEquals(-units, mode.offset(5), 1e-12, "after the release a drag moves nothing");
    }

    @Test
    void aSampleStaysInsideThePanel() {
        double[] sample = at(0);
        mode.press(sample[0], sample[1]);
        mode.drag(sample[0], -5000);
        assertEquals(mode.frame().top(), at(0)[1], 1e-9);
        mode.drag(sample[0], 5000);
        assertEquals(mode.frame().bottom(), at(0)[1], 1e-9);
    }

    @Test
    void aPressAwayFromEverySampleTakesNone() {
        mode.press(300, 130);
        assertEquals(-1, mode.held());
        mode.drag(300, 300);
        assertTrue(!mode.hasOffsets());
    }

    @Test
    void newSamplesForgetTheOffsetsAndEndTheDrag() {
        double[] sample = at(3);
        for (char key : new char[] {'f', 'c', ',', '.'}) {
            mode.press(sample[0], sample[1]);
            mode.drag(sample[0], sample[1] + 20);
            assertTrue(mode.hasOffsets());
            mode.key(key, 0, 0);
            assertTrue(!mode.hasOffsets(), "after " + key);
            assertEquals(-1, mode.held(), "after " + key);
            mode.release();
            sample = at(3);
        }
    }

    @Test
    void figuresHaveThreeSignificantDigits() {
        assertEquals("1.92", FunctionSamples.figure(1.9156));
        assertEquals("0.0150", FunctionSamples.figure(0.01498));
        assertEquals("59.8", FunctionSamples.figure(59.82));
        assertEquals("1235", FunctionSamples.figure(1234.6));
        assertEquals("2.49e-7", FunctionSamples.figure(2.4913e-7));
        assertEquals("3.10e5", FunctionSamples.figure(310_000));
        assertEquals("0.00", FunctionSamples.figure(0));
    }

    @Test
    void figuresChangeNotationAtTheirBounds() {
        assertEquals("0.00100", FunctionSamples.figure(1e-3));
        assertEquals("9.99e-4", FunctionSamples.figure(9.99e-4));
        assertEquals("1.00e5", FunctionSamples.figure(1e5));
        assertEquals("99999", FunctionSamples.figure(99_999.4));
        assertEquals("100", FunctionSamples.figure(100));
        assertEquals("99.9", FunctionSamples.figure(99.94));
        assertEquals("1.23e-15", FunctionSamples.figure(1.234e-15));
    }

    @Test
    void anOffsetOnTheLastSampleCountsAndSamplesBeyondNDoNotExist() {
        assertEquals("", mode.restore(new SamplesState(SampledFunction.RUNGE, NodeSet.EQUISPACED, 3, Method.ITERATIVE,
                List.of(0.0, 0.0, 0.25))));
        assertTrue(mode.hasOffsets());
        assertEquals(0.25, mode.offset(2), 0);
        assertEquals("no sample 3 of 3", org.junit.jupiter.api.Assertions.assertThrows(IllegalArgumentException.class,
                () -> mode.offset(3)).getMessage());
        org.junit.jupiter.api.Assertions.assertThrows(IllegalArgumentException.class, () -> mode.offset(-1));
    }

    @Test
    void aPressJustWithinTheGrabRadiusTakesTheSample() {
        double[] sample = at(4);
        mode.press(sample[0] + FunctionSamples.GRAB_RADIUS, sample[1]);
        assertEquals(4, mode.held());
        mode.release();
        mode.press(sample[0] + FunctionSamples.GRAB_RADIUS + 0.01, sample[1]);
        assertEquals(-1, mode.held());
    }

    @Test
    void theLimitsThemselvesOpen() {
        for (int n : new int[] {2, 40}) {
            assertEquals("", mode.restore(new SamplesState(SampledFunction.ABS, NodeSet.CHEBYSHEV, n, Method.ITERATIVE,
                    List.of())));
            assertEquals(n, mode.n());
        }
        assertEquals("", mode.restore(new SamplesState(SampledFunction.ABS, NodeSet.CHEBYSHEV, 12, Method.RECURSIVE,
                List.of())));
        // |x| is 1 at the end node x = 1; the plot's top is 1.5, its bottom -0.5
        assertEquals("", mode.restore(new SamplesState(SampledFunction.ABS, NodeSet.EQUISPACED, 2, Method.ITERATIVE,
                List.of(-1.5, 0.5 + 1e-13))), "a rounding beyond the edges opens");
        assertTrue(mode.restore(new SamplesState(SampledFunction.ABS, NodeSet.EQUISPACED, 2, Method.ITERATIVE,
                List.of(-1.5 - 1e-9, 0.0))).startsWith("offsets[0] is"));
        assertTrue(mode.restore(new SamplesState(SampledFunction.ABS, NodeSet.EQUISPACED, 2, Method.ITERATIVE,
                List.of(0.0, 0.5 + 1e-9))).startsWith("offsets[1] is"));
    }

    @Test
    void theLargestErrorIsWhereItsColumnIs() {
        for (char key : new char[] {' ', 'c', 'f'}) {
            mode.key(key, 0, 0);
            SampledPolynomial p = mode.polynomial();
            int first = 0;
            while (p.errors()[first] != p.maxError()) {
                first++;
            }
            assertEquals(mode.columns()[first], p.maxErrorX(), 0, "the leftmost column of the largest error, after " + key);
        }
        mode.key('c', 0, 0);
        mode.key('f', 0, 0); // back to Runge at equispaced nodes: the swing next to the ends
        assertEquals(0.94, Math.abs(mode.polynomial().maxErrorX()), 0.01);
    }

    @Test
    void draggedCountsTheSamplesOffF() {
        assertEquals(0, mode.dragged());
        assertEquals("", mode.restore(new SamplesState(SampledFunction.RUNGE, NodeSet.EQUISPACED, 3, Method.ITERATIVE,
                List.of(0.25, 0.0, -0.5))));
        assertEquals(2, mode.dragged());
        assertEquals("", mode.restore(new SamplesState(SampledFunction.SIN, NodeSet.CHEBYSHEV, FunctionSamples.MAX_NODES,
                Method.ITERATIVE, List.of())));
        assertEquals(0, mode.dragged(), "all forty nodes, none dragged");
    }
}
