package lagrange.samples;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.List;
import org.junit.jupiter.api.Test;

class SampledFunctionTest {

    @Test
    void theFunctionsAtClosedFormPoints() {
        assertEquals(1, SampledFunction.RUNGE.at(0), 0);
        assertEquals(1.0 / 26, SampledFunction.RUNGE.at(1), 0);
        assertEquals(1.0 / 26, SampledFunction.RUNGE.at(-1), 0);
        assertEquals(0.5, SampledFunction.ABS.at(-0.5), 0);
        assertEquals(1, SampledFunction.SIN.at(0.5), 0);
        assertEquals(0, SampledFunction.SIN.at(0), 0);
        // StrictMath's exp (fdlibm, the same on every surface) is faithful, not correctly rounded:
        // exp(1) is 2.7182818284590455, one unit in the last place above the double nearest e
        assertEquals(Math.E, SampledFunction.EXP.at(1), Math.ulp(Math.E));
    }

    @Test
    void namesFormulasRangesAndTheCycle() {
        assertEquals(List.of("runge", "abs", "sin", "exp"), List.of(SampledFunction.values()).stream()
                .map(SampledFunction::label).toList());
        assertEquals(List.of("Runge", "|x|", "sin(\u03c0x)", "e^x"), List.of(SampledFunction.values()).stream()
                .map(SampledFunction::title).toList());
        assertEquals("1/(1 + 25x\u00b2)", SampledFunction.RUNGE.formula());
        assertEquals("e^x", SampledFunction.EXP.formula());
        assertEquals(-1, SampledFunction.EXP.low(), 0);
        assertEquals(3, SampledFunction.EXP.high(), 0);
        assertEquals(SampledFunction.ABS, SampledFunction.RUNGE.next());
        assertEquals(SampledFunction.RUNGE, SampledFunction.EXP.next());
        for (SampledFunction f : SampledFunction.values()) {
            // the function's values on [-1, 1] lie inside what the plot shows
            for (double x = -1; x <= 1; x += 1.0 / 64) {
                double y = f.at(x);
                assertEquals(true, y > f.low() && y < f.high(), f + " at " + x);
            }
        }
    }

    @Test
    void nodeSetsNamesAndToggle() {
        assertEquals("equispaced", NodeSet.EQUISPACED.label());
        assertEquals("chebyshev", NodeSet.CHEBYSHEV.label());
        assertEquals("Chebyshev", NodeSet.CHEBYSHEV.title());
        assertEquals("equispaced", NodeSet.EQUISPACED.title());
        assertEquals(NodeSet.CHEBYSHEV, NodeSet.EQUISPACED.other());
        assertEquals(NodeSet.EQUISPACED, NodeSet.CHEBYSHEV.other());
        assertEquals(-1, NodeSet.EQUISPACED.nodes(3, -1, 1)[0], 0);
        assertEquals(Math.cos(Math.PI / 6), NodeSet.CHEBYSHEV.nodes(3, -1, 1)[2], 1e-15);
    }
}
