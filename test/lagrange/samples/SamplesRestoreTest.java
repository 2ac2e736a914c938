package lagrange.samples;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.List;
import lagrange.Neville.Method;
import lagrange.mode.Area;
import org.junit.jupiter.api.Test;

/** Opening a saved state: applied whole, or refused by name with nothing changed. */
class SamplesRestoreTest {

    private final FunctionSamples mode = new FunctionSamples(new Area(10, 122, 590, 524));

    private String restore(SampledFunction f, NodeSet set, int n, Method method, List<Double> offsets) {
        return mode.restore(new SamplesState(f, set, n, method, offsets));
    }

    @Test
    void aStateIsAppliedWhole() {
        assertEquals("", restore(SampledFunction.SIN, NodeSet.CHEBYSHEV, 3, Method.RECURSIVE, List.of(0.25, 0.0, -0.5)));
        assertEquals(SampledFunction.SIN, mode.function());
        assertEquals(NodeSet.CHEBYSHEV, mode.nodeSet());
        assertEquals(3, mode.n());
        assertEquals(Method.RECURSIVE, mode.method());
        assertEquals(0.25, mode.offset(0), 0);
        assertEquals(-0.5, mode.offset(2), 0);
        double x = mode.polynomial().node(0);
        assertEquals(Math.sin(Math.PI * x) + 0.25, mode.polynomial().datum(0), 0);
    }

    @Test
    void valuesTheModeCannotShowAreRefusedByNameAndChangeNothing() {
        restore(SampledFunction.EXP, NodeSet.CHEBYSHEV, 5, Method.ITERATIVE, List.of());
        String status = mode.status();
        assertEquals("n is 1: this mode shows 2 to 40 nodes", restore(SampledFunction.RUNGE, NodeSet.EQUISPACED, 1,
                Method.ITERATIVE, List.of()));
        assertEquals("n is 41: this mode shows 2 to 40 nodes", restore(SampledFunction.RUNGE, NodeSet.EQUISPACED, 41,
                Method.ITERATIVE, List.of()));
        assertEquals("method is recursive with 13 nodes: the recursion draws at most 12",
                restore(SampledFunction.RUNGE, NodeSet.EQUISPACED, 13, Method.RECURSIVE, List.of()));
        assertEquals("offsets has 2 values for 3 nodes: give one a node, or none",
                restore(SampledFunction.RUNGE, NodeSet.EQUISPACED, 3, Method.ITERATIVE, List.of(0.0, 0.1)));
        // Runge's value at node 1 (x = 0) is 1; the plot shows -0.5 to 1.5
        assertEquals("offsets[1] is 0.75: sample 1 would be at 1.75, outside the plot's -0.5 to 1.5",
                restore(SampledFunction.RUNGE, NodeSet.EQUISPACED, 3, Method.ITERATIVE, List.of(0.0, 0.75, 0.0)));
        assertEquals(status, mode.status(), "nothing changed");
        assertEquals("", restore(SampledFunction.RUNGE, NodeSet.EQUISPACED, 3, Method.ITERATIVE, List.of(0.0, 0.5, 0.0)),
                "the plot's edge itself is inside");
    }
}
