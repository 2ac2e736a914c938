package lagrange.plot;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

/**
 * The pyramid's curves: each run's polynomial at every column, sampled again only after an edit,
 * and none while two points share a t.
 */
class PyramidCurvesTest {

    private final FunctionPlot plot = new FunctionPlot(600, 600);
    private final Pyramid pyramid = plot.pyramid();

    @Test
    void eachRunsCurveIsItsPolynomialAtEveryColumn() {
        plot.key('v', 0, 0);
        for (int x = 0; x < 600; x += 53) {
            plot.hover(x, 0);
            for (int j = 0; j < 5; j++) {
                for (int i = 0; i + j < 5; i++) {
                    assertEquals(pyramid.atProbe().value(j, i), pyramid.curve(j, i)[x], 0,
                            "P" + i + ".." + (i + j) + " at " + x);
                }
            }
        }
    }

    @Test
    void nothingIsComputedAgainThatDidNotChange() {
        plot.hover(300, 0);
        for (int frame = 0; frame < 3; frame++) {
            pyramid.atProbe();
            pyramid.curve(2, 0);
            pyramid.curve(1, 1);
        }
        assertEquals(1, pyramid.computations(), "frames without a change: the values once");
        assertEquals(2, pyramid.samplings(), "levels 2 and 1, once each");
        plot.hover(301, 0);
        pyramid.atProbe();
        pyramid.curve(2, 0);
        assertEquals(2, pyramid.computations(), "a probe move: the values at t* again");
        assertEquals(2, pyramid.samplings(), "a probe move samples no curve");
        plot.press(200, 200);
        plot.drag(210, 200);
        pyramid.atProbe();
        pyramid.curve(2, 0);
        pyramid.curve(2, 1);
        assertEquals(3, pyramid.computations());
        assertEquals(3, pyramid.samplings(), "an edit: the level asked for is sampled again, once");
    }

    @Test
    void withTwoPointsOnOneTThereIsNoPyramid() {
        assertTrue(pyramid.hasPolynomial());
        plot.press(200, 200);
        plot.drag(400, 200);
        assertFalse(pyramid.hasPolynomial());
    }

    @Test
    void theLastConstraintAtTZeroIsSampledLikeAnyOther() {
        plot.press(590, 300);
        plot.drag(0, 300);
        plot.release();
        assertEquals(0, plot.t(4));
        plot.hover(0, 0);
        assertEquals(300, pyramid.curve(1, 3)[0], 0);
        assertEquals(pyramid.atProbe().value(1, 2), pyramid.curve(1, 2)[0], 0);
    }
}
