package lagrange.plot;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Optional;
import lagrange.Neville.Method;
import lagrange.mode.Mode.Arrow;
import org.junit.jupiter.api.Test;

/** 't' holds t* where it is, so that the pointer can go to a point or a key; an opened file's t* starts held. */
class ProbeHoldTest {

    private static FunctionPlot withPyramid() {
        FunctionPlot plot = new FunctionPlot(600, 600);
        plot.key('v', 0, 0);
        plot.hover(300, 300);
        return plot;
    }

    @Test
    void tHoldsTheProbeAgainstThePointerAndFreesItAgain() {
        FunctionPlot plot = withPyramid();
        assertFalse(plot.pyramid().probeHeld());
        plot.key('t', 300, 300);
        assertTrue(plot.pyramid().probeHeld());
        plot.hover(200, 200);
        assertEquals(300, plot.pyramid().probe(), "held: the pointer moved over point 2, t* stayed");
        plot.arrow(Arrow.RIGHT);
        assertEquals(301, plot.pyramid().probe(), "an arrow still steps a held probe");
        plot.key('T', 200, 200);
        assertFalse(plot.pyramid().probeHeld());
        plot.hover(200, 200);
        assertEquals(200, plot.pyramid().probe(), "freed: it follows the pointer again");
    }

    @Test
    void withoutThePyramidTSaysHowToShowIt() {
        FunctionPlot plot = new FunctionPlot(600, 600);
        plot.key('t', 0, 0);
        assertFalse(plot.pyramid().probeHeld());
        assertTrue(plot.message().contains("press v"), plot.message());
    }

    @Test
    void anOpenedFilesProbeStartsHeldAndOneWithoutThePyramidDoesNot() {
        FunctionPlot plot = new FunctionPlot(600, 600);
        List<PlotState.Constraint> points = List.of(new PlotState.Constraint(100, 300),
                new PlotState.Constraint(200, 200), new PlotState.Constraint(400, 400));
        assertEquals("", plot.restore(new PlotState(points, 3, -1, Method.ITERATIVE,
                Optional.of(new PlotState.Pyramid(150, 1)))));
        plot.hover(390, 300);
        assertEquals(150, plot.pyramid().probe(), "the file's t*, although the pointer entered the window");
        assertTrue(plot.pyramid().probeHeld());
        assertEquals("", plot.restore(new PlotState(points, 3, -1, Method.ITERATIVE, Optional.empty())));
        assertFalse(plot.pyramid().probeHeld());
        plot.key('v', 0, 0);
        plot.hover(390, 300);
        assertEquals(390, plot.pyramid().probe());
    }

    @Test
    void thePanelWritesEveryPointsT() {
        FunctionPlot plot = withPyramid();
        ProbeValues values = plot.pyramid().atProbe();
        String[] expected = {"10", "100", "200", "400", "590"};
        for (int i = 0; i < expected.length; i++) {
            assertEquals(expected[i], values.nodeText(i));
        }
    }
}
