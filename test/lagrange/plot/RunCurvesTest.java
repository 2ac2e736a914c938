package lagrange.plot;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.Arrays;
import lagrange.Neville;
import lagrange.mode.Area;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

/** The run curves follow every moved point, and only the runs through it are sampled again. */
class RunCurvesTest {

    private static final double[] TS = {10, 100, 200, 400, 590};
    private static final double[] YS = {500, 300, 200, 400, 300};
    private static final int COLUMNS = 600;

    private final Constraints constraints = new Constraints(Area.window(600, 600), TS, YS);
    private final double[] columns = new double[COLUMNS];
    private final RunCurves curves;

    RunCurvesTest() {
        Arrays.setAll(columns, x -> x);
        curves = new RunCurves(constraints, columns);
    }

    /** Every run of every level against Neville through that run's constraints as they are now. */
    private void assertEveryRunFollows() {
        for (int j = 0; j < TS.length; j++) {
            for (int i = 0; i + j < TS.length; i++) {
                double[] ts = new double[j + 1];
                double[] ys = new double[j + 1];
                for (int k = 0; k <= j; k++) {
                    ts[k] = constraints.t(i + k);
                    ys[k] = constraints.y(i + k);
                }
                double[] curve = curves.curve(j, i);
                for (int x = 0; x < COLUMNS; x += 37) {
                    assertEquals(Neville.iterative(ts, ys, x), curve[x], 0, "run " + i + ".." + (i + j) + " at " + x);
                }
            }
        }
    }

    @ParameterizedTest(name = "point {0} moved")
    @ValueSource(ints = {0, 1, 2, 3, 4})
    void eachRunFollowsAMovedPointAtEitherEndOrInside(int moved) {
        assertEveryRunFollows();
        constraints.move(moved, constraints.t(moved) + 7, constraints.y(moved) - 30);
        assertEveryRunFollows();
    }

    @ParameterizedTest(name = "point {0} moved")
    @ValueSource(ints = {0, 2, 4})
    void aMovedPointSamplesOnlyTheRunsThroughIt(int moved) {
        assertEveryRunFollows();
        int before = curves.runSamplings;
        constraints.move(moved, constraints.t(moved) + 7, constraints.y(moved) - 30);
        assertEveryRunFollows();
        int through = 0;
        for (int j = 0; j < TS.length; j++) {
            for (int i = 0; i + j < TS.length; i++) {
                through += i <= moved && moved <= i + j ? 1 : 0;
            }
        }
        assertEquals(through, curves.runSamplings - before, "the runs that contain point " + moved);
    }
}
