package lagrange.plot;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

/**
 * The function plot's keys for its points: digits select one, comma and period hide, show and add
 * them, and what the plot says when it refuses.
 */
class FunctionPlotPointsTest {

    private final FunctionPlot plot = new FunctionPlot(600, 600);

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
    void commaAtOnePointSaysWhy() {
        for (int k = 0; k < 5; k++) {
            plot.key(',', 0, 0);
        }
        assertEquals(1, plot.n());
        assertTrue(plot.message().contains("at least one point"), plot.message());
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
    void aPointCanBeAddedAtTZero() {
        plot.key('.', 0, 300);
        assertEquals(6, plot.count(), plot.message());
        assertEquals(0, plot.t(5));
    }
}
