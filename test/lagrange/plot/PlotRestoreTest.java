package lagrange.plot;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Optional;
import lagrange.Neville.Method;
import lagrange.mode.Area;
import org.junit.jupiter.api.Test;

/** A saved plot opens as written where the plot can show it, moved in with a word, or refused by name. */
class PlotRestoreTest {

    private static final Area AREA = new Area(10, 122, 590, 520);
    private final FunctionPlot plot = new FunctionPlot(600, AREA);

    private static PlotState state(int n, Optional<PlotState.Pyramid> pyramid, double... tys) {
        PlotState.Constraint[] constraints = new PlotState.Constraint[tys.length / 2];
        for (int i = 0; i < constraints.length; i++) {
            constraints[i] = new PlotState.Constraint(tys[2 * i], tys[2 * i + 1]);
        }
        return new PlotState(List.of(constraints), n, -1, Method.ITERATIVE, pyramid);
    }

    private static Optional<PlotState.Pyramid> pyramid(double probe, int level) {
        return Optional.of(new PlotState.Pyramid(probe, level));
    }

    private String described() {
        return plot.count() + " " + plot.n() + " " + plot.t(0) + " " + plot.y(0) + " " + plot.pyramid().isShown() + " "
                + plot.pyramid().probe() + " " + plot.pyramid().level() + " " + plot.method();
    }

    private void assertRefused(String refusal, PlotState state) {
        String before = described();
        assertEquals(refusal, plot.restore(state));
        assertEquals(before, described(), "nothing changed");
    }

    @Test
    void anyProbeOnThePlotsColumnsIsTakenAsItIs() {
        assertEquals("", plot.restore(state(3, pyramid(300.5, 2), 100, 200, 200, 300, 400, 250)));
        assertEquals(300.5, plot.pyramid().probe());
        assertEquals(2, plot.pyramid().level());
        assertEquals("", plot.restore(state(3, pyramid(0, 1), 100, 200, 200, 300, 400, 250)));
        assertEquals(0, plot.pyramid().probe());
        assertEquals("", plot.restore(state(3, pyramid(599, 1), 100, 200, 200, 300, 400, 250)));
        assertEquals(599, plot.pyramid().probe());
    }

    @Test
    void aProbeOffThePlotIsRefusedNotClamped() {
        assertRefused("probe is 5000: t* is a column of the plot, 0 to 599",
                state(3, pyramid(5000, 1), 100, 200, 200, 300, 400, 250));
        assertRefused("probe is -0.5: t* is a column of the plot, 0 to 599",
                state(3, pyramid(-0.5, 1), 100, 200, 200, 300, 400, 250));
        assertRefused("probe is 599.5: t* is a column of the plot, 0 to 599",
                state(3, pyramid(599.5, 1), 100, 200, 200, 300, 400, 250));
    }

    @Test
    void aLevelThePointsDoNotHaveIsRefusedNotClamped() {
        assertRefused("level is 9: with n = 3 the pyramid's levels are 1 to 2",
                state(3, pyramid(300, 9), 100, 200, 200, 300, 400, 250));
        assertRefused("level is 0: with n = 3 the pyramid's levels are 1 to 2",
                state(3, pyramid(300, 0), 100, 200, 200, 300, 400, 250));
        assertRefused("level is 2: with n = 2 the pyramid's levels are only 1",
                state(2, pyramid(300, 2), 100, 200, 200, 300, 400, 250));
        assertRefused("level is 1: with n = 1 the pyramid's levels are only 0",
                state(1, pyramid(300, 1), 100, 200, 200, 300, 400, 250));
        // the level as a snapshot of one point writes it
        assertEquals("", plot.restore(state(1, pyramid(300, 0), 100, 200, 200, 300, 400, 250)));
        assertEquals(0, plot.pyramid().level());
        assertEquals("", plot.restore(state(3, pyramid(300, 2), 100, 200, 200, 300, 400, 250)));
        assertEquals(2, plot.pyramid().level());
        assertEquals("", plot.restore(state(3, pyramid(300, 1), 100, 200, 200, 300, 400, 250)));
        assertEquals(1, plot.pyramid().level());
    }

    @Test
    void aSelectionOrACountThePlotCannotHoldIsRefused() {
        assertRefused("selected is 2: it must be a point in use, 0 to 1, or none",
                new PlotState(List.of(new PlotState.Constraint(100, 200), new PlotState.Constraint(200, 300),
                        new PlotState.Constraint(300, 300)), 2, 2, Method.ITERATIVE, Optional.empty()));
        assertRefused("selected is -2: it must be a point in use, 0 to 1, or none",
                new PlotState(List.of(new PlotState.Constraint(100, 200), new PlotState.Constraint(200, 300)), 2, -2,
                        Method.ITERATIVE, Optional.empty()));
        assertEquals("", plot.restore(new PlotState(List.of(new PlotState.Constraint(100, 200),
                new PlotState.Constraint(200, 300)), 2, 1, Method.ITERATIVE, Optional.empty())));
        assertEquals(1, plot.selected());
        assertRefused("constraints: a plot has 1 to 10 points (keys 0-9), not 0", state(1, Optional.empty()));
        double[] eleven = new double[22];
        for (int i = 0; i < 11; i++) {
            eleven[2 * i] = 20 + 50 * i;
            eleven[2 * i + 1] = 300;
        }
        assertRefused("constraints: a plot has 1 to 10 points (keys 0-9), not 11", state(1, Optional.empty(), eleven));
        assertEquals("", plot.restore(state(10, Optional.empty(), java.util.Arrays.copyOf(eleven, 20))));
        assertEquals(10, plot.count());
        assertEquals("", plot.restore(state(1, Optional.empty(), 300, 300)));
        assertEquals(1, plot.count());
    }

    @Test
    void openingEndsTheDragThatWasHeld() {
        plot.press(10, 500);
        assertEquals("", plot.restore(state(2, Optional.empty(), 100, 200, 200, 300)));
        plot.drag(400, 400);
        assertEquals(100, plot.t(0), "the drag moves nothing of the opened plot");
        assertEquals(200, plot.y(0));
    }

    @Test
    void aBadNIsSaidBeforeThePyramid() {
        assertRefused("n is 4: it must be 1 to 3, the number of constraints",
                state(4, pyramid(5000, 9), 100, 200, 200, 300, 400, 250));
    }

    @Test
    void aPointOnTheWindowButUnderTheHeaderOpensMovedInAndSaysSo() {
        assertEquals("", plot.restore(state(2, Optional.empty(), 20, 100, 200, 300)));
        assertEquals(20, plot.t(0));
        assertEquals(122, plot.y(0));
        assertEquals(200, plot.t(1));
        assertEquals(300, plot.y(1));
        assertEquals("constraints[0] moved from (20, 100) to (20, 122), into the drawing area 10..590 x 122..520",
                plot.message());
        plot.key('r', 0, 0);
        assertEquals("", plot.message(), "said until the next action");
        assertEquals("", plot.restore(state(2, Optional.empty(), 20, 200, 200, 300)));
        assertEquals("", plot.message(), "nothing moved, nothing said");
    }

    @Test
    void aPointOffTheWindowIsRefusedWithTheNumberAsWritten() {
        assertRefused("constraints[1] at (10, 1.0E308) is off the window (0..599 x 0..599)",
                state(2, Optional.empty(), 100, 200, 10, 1e308));
        String refusal = plot.restore(state(2, Optional.empty(), 5, 200, 9, 300));
        assertTrue(refusal.startsWith("constraints 0 and 1 have the same t = 10"), refusal);
    }
}
