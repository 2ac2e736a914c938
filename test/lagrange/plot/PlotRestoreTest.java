package lagrange.plot;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import lagrange.Neville.Method;
import lagrange.mode.Area;
import org.junit.jupiter.api.Test;

/** A saved plot comes back by the plot's own rules, or is refused and changes nothing. */
class PlotRestoreTest {

    private static final Area AREA = new Area(10, 94, 590, 524);
    private final FunctionPlot plot = new FunctionPlot(600, AREA);

    private static PlotState state(int n, int selected, double... tys) {
        List<PlotState.Constraint> constraints = new ArrayList<>();
        for (int i = 0; i < tys.length; i += 2) {
            constraints.add(new PlotState.Constraint(tys[i], tys[i + 1]));
        }
        return new PlotState(constraints, n, selected, Method.ITERATIVE, Optional.empty());
    }

    /** Everything a snapshot of the plot writes. */
    private String described() {
        StringBuilder all = new StringBuilder(plot.n() + " of " + plot.count() + ", selected " + plot.selected()
                + ", " + plot.method() + ":");
        for (int i = 0; i < plot.count(); i++) {
            all.append(" (").append(plot.t(i)).append(", ").append(plot.y(i)).append(")");
        }
        return all.toString();
    }

    @Test
    void aStateComesBackWholeEvenWithFewerConstraintsThanBefore() {
        plot.key('.', 300, 300); // a sixth point: the restored state must drop it
        plot.press(100, 300);
        plot.key('9', 0, 0); // a notice, which opening clears
        assertEquals("", plot.restore(state(2, 1, 50, 100, 150, 200, 250, 300)));
        assertEquals("2 of 3, selected 1, ITERATIVE: (50.0, 100.0) (150.0, 200.0) (250.0, 300.0)", described());
        assertEquals("", plot.message());
        double[] curve = plot.curve();
        assertNotNull(curve);
        assertEquals(100 + 0.5 * 100, curve[100], 1e-12, "the line through the two points in use");
        plot.drag(500, 500);
        assertEquals("2 of 3, selected 1, ITERATIVE: (50.0, 100.0) (150.0, 200.0) (250.0, 300.0)", described(),
                "the press before opening holds nothing after it");
    }

    @Test
    void thePyramidShowsTheOpenedPointsEvenAtTheSameNProbeAndLevel() {
        // as 'o' opening practice problem 4 after problem 3: four points each, t* and level alike
        Optional<PlotState.Pyramid> shown = Optional.of(new PlotState.Pyramid(300, 1));
        assertEquals("", plot.restore(new PlotState(List.of(new PlotState.Constraint(100, 200),
                new PlotState.Constraint(200, 300), new PlotState.Constraint(400, 250), new PlotState.Constraint(500, 400)),
                4, -1, Method.ITERATIVE, shown)));
        double before = plot.pyramid().atProbe().value(1, 1);
        double[] runBefore = plot.pyramid().curve(1, 1).clone();
        double[] ts = {100, 260, 340, 500};
        double[] ys = {300, 200, 450, 350};
        List<PlotState.Constraint> opened = new ArrayList<>();
        for (int i = 0; i < ts.length; i++) {
            opened.add(new PlotState.Constraint(ts[i], ys[i]));
        }
        assertEquals("", plot.restore(new PlotState(opened, 4, -1, Method.ITERATIVE, shown)));
        ProbeValues values = plot.pyramid().atProbe();
        assertEquals(java.util.Arrays.deepToString(lagrange.Neville.tableau(ts, ys, 300)),
                java.util.Arrays.deepToString(values.tableau()), "the tableau at t* of the opened points");
        assertEquals(java.util.Arrays.toString(lagrange.Neville.weights(ts, 300)),
                java.util.Arrays.toString(new double[] {values.weight(0), values.weight(1), values.weight(2), values.weight(3)}));
        assertTrue(values.value(1, 1) != before, "not the old points' value");
        double[] run = plot.pyramid().curve(1, 1);
        assertEquals(lagrange.Neville.iterative(new double[] {260, 340}, new double[] {200, 450}, 300), run[300], 1e-9,
                "the run P12 through the opened points 1 and 2");
        assertTrue(run[300] != runBefore[300], "not the old run");
    }

    @Test
    void aSelectionOfNoneAndTheRecursiveMethodComeBack() {
        plot.key('i', 0, 0);
        plot.key('1', 0, 0);
        PlotState recursive = new PlotState(List.of(new PlotState.Constraint(100, 200)), 1, -1, Method.RECURSIVE,
                Optional.empty());
        assertEquals("", plot.restore(recursive));
        assertEquals(-1, plot.selected());
        assertEquals(Method.RECURSIVE, plot.method());
    }

    @Test
    void pointsJustOffTheAreaAreClampedInAsAClickThereWouldBe() {
        assertEquals("", plot.restore(state(2, -1, 0, 84, 600, 534)));
        assertEquals("2 of 2, selected -1, ITERATIVE: (10.0, 94.0) (590.0, 524.0)", described());
    }

    @Test
    void aRefusedStateChangesNothing() {
        String before = described();
        assertRefused("far off the window", state(1, -1, -0.5, 300));
        assertRefused("constraint 1 at (300, 535.5) is far off the window", state(2, -1, 100, 300, 300, 535.5));
        assertRefused("far off the window", state(1, -1, 100, 83.5));
        assertRefused("far off the window", state(1, -1, 600.5, 300));
        assertRefused("constraints 0 and 2 have the same t = 100", state(3, -1, 100, 200, 200, 300, 100, 400));
        assertRefused("constraints 0 and 1 have the same t = 10", state(2, -1, 5, 200, 10, 300));
        assertRefused("a plot has 1 to 10 points (keys 0-9), not 0", state(0, -1));
        double[] eleven = new double[22];
        for (int i = 0; i < 11; i++) {
            eleven[2 * i] = 20 + 50 * i;
            eleven[2 * i + 1] = 300;
        }
        assertRefused("not 11", state(11, -1, eleven));
        assertRefused("n is 3: it must be 1 to 2", state(3, -1, 100, 200, 200, 300));
        assertRefused("n is 0", state(0, -1, 100, 200));
        assertRefused("selected is 2: it must be a point in use, 0 to 1, or none", state(2, 2, 100, 200, 200, 300, 300, 1));
        assertRefused("selected is -2", state(2, -2, 100, 200, 200, 300));
        assertRefused("n is 5", state(5, 7, 100, 200, 200, 300));
        assertEquals(before, described());
    }

    @Test
    void tenPointsAreAllowed() {
        double[] ten = new double[20];
        for (int i = 0; i < 10; i++) {
            ten[2 * i] = 20 + 50 * i;
            ten[2 * i + 1] = 300;
        }
        assertEquals("", plot.restore(state(10, 9, ten)));
        assertEquals(10, plot.n());
        assertEquals(9, plot.selected());
    }

    private void assertRefused(String part, PlotState state) {
        String refusal = plot.restore(state);
        assertTrue(refusal.contains(part), refusal);
    }

    @Test
    void oneSinglePointInUseCanOnlyBeSelectedAsPointZero() {
        String refused = plot.restore(state(1, 1, 50, 100, 150, 200));
        assertTrue(refused.contains("selected is 1"), refused);
        assertEquals(5, plot.n(), "nothing changed");
    }

    @Test
    void thePyramidViewComesBackWithItsProbeKeptOnThePlotAndItsLevel() {
        PlotState shown = new PlotState(state(4, -1, 50, 100, 150, 200, 250, 300, 350, 250).constraints(), 4, -1,
                Method.ITERATIVE, Optional.of(new PlotState.Pyramid(250, 2)));
        assertEquals("", plot.restore(shown));
        assertTrue(plot.pyramid().isShown());
        assertEquals(250, plot.pyramid().probe());
        assertEquals(2, plot.pyramid().level());
        PlotState far = new PlotState(shown.constraints(), 4, -1, Method.ITERATIVE,
                Optional.of(new PlotState.Pyramid(10_000, 3)));
        assertEquals("", plot.restore(far));
        assertEquals(599, plot.pyramid().probe(), "the last column");
        assertEquals(3, plot.pyramid().level());
        assertEquals("", plot.restore(state(4, -1, 50, 100, 150, 200, 250, 300, 350, 250)));
        assertTrue(!plot.pyramid().isShown(), "no probe in the file: the view is off");
    }
}
