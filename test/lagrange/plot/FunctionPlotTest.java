package lagrange.plot;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import lagrange.Neville.Method;
import lagrange.Neville;
import lagrange.mode.Area;
import org.junit.jupiter.api.Test;

class FunctionPlotTest {

    private final FunctionPlot plot = new FunctionPlot(600, 600);

    @Test
    void startsWithTheLecturesFiveConstraintsAllInUse() {
        assertEquals(5, plot.count());
        assertEquals(5, plot.n());
        assertEquals(-1, plot.selected());
        assertEquals(Method.RECURSIVE, plot.method());
        double[] ts = {10, 100, 200, 400, 590};
        double[] ys = {500, 300, 200, 400, 300};
        for (int i = 0; i < 5; i++) {
            assertEquals(ts[i], plot.t(i));
            assertEquals(ys[i], plot.y(i));
        }
        assertEquals("", plot.message());
    }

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
    void digitsSelectOnlyConstraintsInUse() {
        plot.key('3', 0, 0);
        assertEquals(3, plot.selected());
        plot.key('7', 0, 0);
        assertEquals(3, plot.selected(), "there is no constraint 7");
        assertTrue(plot.message().contains("no point 7"));
        plot.key(',', 0, 0);
        plot.key('4', 0, 0);
        assertEquals(3, plot.selected(), "constraint 4 is out of use when n = 4");
    }

    @Test
    void aPressSelectsTheNearestConstraintAndADragMovesItByTheMousesStep() {
        plot.press(395, 410);
        assertEquals(3, plot.selected());
        plot.drag(405, 400);
        plot.drag(425, 380);
        plot.release();
        assertEquals(430, plot.t(3));
        assertEquals(370, plot.y(3));
        assertEquals(370, plot.curve()[430], 0);
        // the other constraints stay
        assertEquals(200, plot.t(2));
    }

    @Test
    void aPointSelectedByKeyDuringADragIsNotDragged() {
        plot.press(200, 200);
        plot.key('0', 0, 0);
        plot.drag(250, 250);
        assertEquals(10, plot.t(0));
        assertEquals(200, plot.t(2));
    }

    @Test
    void aDragAfterTheReleaseMovesNothing() {
        plot.press(200, 200);
        plot.release();
        plot.drag(300, 300);
        assertEquals(200, plot.t(2));
        assertEquals(200, plot.y(2));
    }

    @Test
    void aPointPushedAgainstTheEdgeComesBackUnderTheMouse() {
        plot.press(102, 303);
        plot.drag(-400, 303);
        assertEquals(0, plot.t(1));
        plot.drag(102, 303);
        assertEquals(100, plot.t(1), "the spot grabbed is under the mouse again");
        assertEquals(300, plot.y(1));
    }

    @Test
    void aDragNeverTakesAConstraintOffTheWindow() {
        plot.press(10, 500);
        plot.drag(-500, 2000);
        assertEquals(0, plot.t(0));
        assertEquals(599, plot.y(0));
    }

    @Test
    void inAnAreaTheConstraintsStayInsideItAndTheCurveStillSpansEveryColumn() {
        FunctionPlot inArea = new FunctionPlot(600, new Area(10, 94, 590, 524));
        assertEquals(590, inArea.t(4), "the lecture's constraints fit the sketch's area");
        inArea.press(200, 200);
        inArea.drag(200, -300);
        assertEquals(94, inArea.y(2));
        assertEquals(600, inArea.curve().length);
    }

    @Test
    void commaAtOnePointSaysWhy() {
        for (int k = 0; k < 5; k++) {
            plot.key(',', 0, 0);
        }
        assertEquals(1, plot.n());
        assertTrue(plot.message().contains("at least one point"), plot.message());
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
    void commaAndPeriodKeepNWithinOneAndTheNumberOfConstraints() {
        for (int k = 0; k < 8; k++) {
            plot.key(',', 0, 0);
        }
        assertEquals(1, plot.n());
        // one constraint: the constant through it
        assertEquals(500, plot.curve()[321], 0);
        for (int k = 0; k < 4; k++) {
            plot.key('.', 0, 0);
        }
        assertEquals(5, plot.n());
        assertEquals(5, plot.count(), "hidden constraints come back before new ones are added");
    }

    @Test
    void periodWithAllInUseAppendsAConstraintAtTheMouse() {
        plot.key('.', 300, 123);
        assertEquals(6, plot.count());
        assertEquals(6, plot.n());
        assertEquals(5, plot.selected());
        assertEquals(300, plot.t(5));
        assertEquals(123, plot.y(5));
        assertEquals(123, plot.curve()[300], 0);
    }

    @Test
    void anAppendedConstraintAtAnExistingTIsRefusedWithAMessage() {
        plot.key('.', 400, 50);
        assertEquals(5, plot.count());
        assertTrue(plot.message().contains("point 3 already has t = 400"), plot.message());
    }

    @Test
    void atMostTenConstraints() {
        for (int k = 0; k < 20; k++) {
            plot.key('.', 20 + 11 * k, 300);
        }
        assertEquals(FunctionPlot.MAX_CONSTRAINTS, plot.count());
        assertTrue(plot.message().contains("at most 10"));
        for (double y : plot.curve()) {
            assertTrue(Double.isFinite(y));
        }
    }

    @Test
    void aConstraintDraggedOntoAnothersTHidesTheCurveAndSaysWhyUntilTheyDiffer() {
        plot.press(200, 200);
        plot.drag(400, 200);
        assertNull(plot.curve());
        assertTrue(plot.message().contains("points 2 and 3 have the same t = 400"), plot.message());
        plot.drag(401, 200);
        assertNotNull(plot.curve());
        assertEquals("", plot.message());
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
    void aDigitForAnUnusedPointAnswersAsTheAnimationDoes() {
        plot.key('7', 0, 0);
        assertEquals("no point 7: they are numbered 0 to 4", plot.message());
        plot.key('1', 0, 0);
        assertEquals("", plot.message(), "the next action clears it");
    }

    @Test
    void aRefusalAndAMissingCurveAreBothSaidJoinedBySemicolon() {
        plot.press(200, 200);
        plot.drag(400.5, 200);
        plot.release();
        plot.press(400, 400);
        plot.drag(400.5, 400);
        plot.key('8', 0, 0);
        assertEquals("no point 8: they are numbered 0 to 4; "
                + "no curve: points 2 and 3 have the same t = 400.5; drag one aside", plot.message());
    }

    @Test
    void hidingTheSelectedPointDeselectsItButHidingAnotherDoesNot() {
        plot.key('3', 0, 0);
        plot.key(',', 0, 0);
        assertEquals(3, plot.selected(), "point 3 is still in use at n = 4");
        plot.key(',', 0, 0);
        assertEquals(-1, plot.selected(), "point 3 is hidden at n = 3");
    }

    @Test
    void theHelpHasTwoShortLinesWithEveryKeyOfTheMode() {
        String[] lines = plot.help().split("\n");
        assertEquals(2, lines.length);
        for (String line : lines) {
            assertTrue(line.length() <= 95, line.length() + " characters: " + line);
        }
        for (String key : new String[] {"0-9", "r / i", ", / .", "at the mouse", "v:", "\u2190 / \u2192: t*", "\u2191 / \u2193: level", "e: explain", "t: hold t*"}) {
            assertTrue(plot.help().contains(key), key);
        }
        assertFalse(plot.help().contains("snap") || plot.help().contains("TAB"), "the header says those for every mode");
    }

    @Test
    void aPointDraggedOffTheSketchsAreaStopsBesidePointZeroAndTheCurveStays() {
        FunctionPlot inArea = new FunctionPlot(600, new Area(10, 94, 590, 524));
        inArea.press(100, 300);
        inArea.drag(-300, 300);
        assertEquals(11, inArea.t(1));
        assertNotNull(inArea.curve());
        assertEquals("", inArea.message());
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

    @Test
    void theModeIsNamedAndKeepsItsArea() {
        Area area = new Area(10, 94, 590, 524);
        assertEquals("function plot", plot.name());
        assertEquals(area, new FunctionPlot(600, area).area());
    }

    @Test
    void aPlotNeedsAColumnAndOneIsEnough() {
        org.junit.jupiter.api.Assertions.assertThrows(IllegalArgumentException.class,
                () -> new FunctionPlot(0, Area.window(600, 600)));
        assertEquals(1, new FunctionPlot(1, Area.window(600, 600)).curve().length);
    }

    @Test
    void onlyConstraintsThatExistHaveCoordinates() {
        org.junit.jupiter.api.Assertions.assertThrows(IllegalArgumentException.class, () -> plot.t(5));
        org.junit.jupiter.api.Assertions.assertThrows(IllegalArgumentException.class, () -> plot.y(-1));
        assertEquals(300, plot.y(4));
    }

    @Test
    void digitsZeroAndNineSelectAndTheirNeighbourCharactersDoNot() {
        for (int k = 0; k < 5; k++) {
            plot.key('.', 30 + 100 * k, 150);
        }
        plot.key('0', 0, 0);
        assertEquals(0, plot.selected());
        plot.key('9', 0, 0);
        assertEquals(9, plot.selected());
        plot.key('/', 0, 0);
        plot.key(':', 0, 0);
        assertEquals(9, plot.selected());
        assertEquals("", plot.message());
    }

    @Test
    void aPointAddedDuringADragIsNotDraggedNorIsTheOneHeld() {
        plot.press(200, 200);
        plot.key('.', 300, 123);
        assertEquals(5, plot.selected());
        plot.drag(250, 250);
        assertEquals(200, plot.t(2));
        assertEquals(300, plot.t(5));
    }

    @Test
    void aPointCanBeAddedAtTZero() {
        plot.key('.', 0, 300);
        assertEquals(6, plot.count(), plot.message());
        assertEquals(0, plot.t(5));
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
