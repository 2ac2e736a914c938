package lagrange.plot;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import lagrange.Neville.Method;
import lagrange.Neville;
import org.junit.jupiter.api.Test;

/**
 * The function plot's curve: the polynomial through the points in use at every column, the same
 * by either method (r / i), and computed again only after an edit.
 */
class FunctionPlotCurveTest {

    private final FunctionPlot plot = new FunctionPlot(600, 600);

    @Test
    void theCurveIsThePolynomialAtEveryPixelColumn() {
        double[] curve = plot.curve();
        assertEquals(600, curve.length);
        double[] ts = {10, 100, 200, 400, 590};
        double[] ys = {500, 300, 200, 400, 300};
        for (int x = 0; x < 600; x += 37) {
            assertEquals(Neville.iterative(ts, ys, x), curve[x], 0);
        }
        assertEquals(200, curve[200], 0);
    }

    @Test
    void rAndISwitchTheMethodAndTheCurveStaysTheSame() {
        double[] recursive = plot.curve().clone();
        plot.key('i', 0, 0);
        assertEquals(Method.ITERATIVE, plot.method());
        assertEquals(java.util.Arrays.toString(recursive), java.util.Arrays.toString(plot.curve()));
        plot.key('r', 0, 0);
        assertEquals(Method.RECURSIVE, plot.method());
    }

    @Test
    void theCurveIsComputedAgainOnlyAfterAnEdit() {
        double value = plot.curve()[250];
        for (int frame = 0; frame < 5; frame++) {
            plot.curve();
            plot.message();
        }
        plot.key('1', 0, 0);
        plot.press(100, 300);
        plot.curve();
        assertEquals(1, plot.curveComputations(), "frames, a selection and a press change nothing");
        plot.drag(100, 320);
        plot.drag(100, 330);
        assertTrue(plot.curve()[250] != value, "a drag changes the curve");
        plot.curve();
        assertEquals(2, plot.curveComputations(), "two drags in one frame: one computation");
    }

    @Test
    void upperCaseRAndIActAsLowerCase() {
        plot.key('I', 0, 0);
        assertEquals(Method.ITERATIVE, plot.method());
        plot.key('R', 0, 0);
        assertEquals(Method.RECURSIVE, plot.method());
    }

    @Test
    void vAndTheArrowsLeaveTheCurveAlone() {
        plot.curve();
        plot.key('v', 0, 0);
        plot.arrow(lagrange.mode.Mode.Arrow.UP);
        plot.arrow(lagrange.mode.Mode.Arrow.RIGHT);
        plot.hover(123, 456);
        plot.curve();
        assertEquals(1, plot.curveComputations());
    }

    @org.junit.jupiter.api.Test
    void theCurveFollowsEveryChangeOfThePointsInUseAndOfTheMethod() {
        FunctionPlot plot = new FunctionPlot(600, 600);
        double[] ts = {10, 100, 200, 400, 590};
        double[] ys = {500, 300, 200, 400, 300};
        plot.curve();
        plot.key(',', 0, 0);
        // the cubic through the first four points
        assertEquals(Neville.iterative(java.util.Arrays.copyOf(ts, 4), java.util.Arrays.copyOf(ys, 4), 500),
                plot.curve()[500], 0);
        plot.key('.', 0, 0);
        assertEquals(Neville.iterative(ts, ys, 500), plot.curve()[500], 0, "the fifth point back");
        plot.key('.', 350, 250);
        assertEquals(250, plot.curve()[350], 0, "a sixth point, at the mouse, on the curve");
        int computed = plot.curveComputations();
        plot.key('i', 0, 0);
        plot.curve();
        assertEquals(computed + 1, plot.curveComputations(), "the other method draws the curve anew");
        PlotState line = new PlotState(java.util.List.of(new PlotState.Constraint(100, 100),
                new PlotState.Constraint(500, 300)), 2, -1, Method.RECURSIVE, java.util.Optional.empty());
        assertEquals("", plot.restore(line));
        assertEquals(200, plot.curve()[300], 0, "an opened file's line");
    }
}
