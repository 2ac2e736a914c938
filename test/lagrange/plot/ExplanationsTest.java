package lagrange.plot;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotSame;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Optional;
import lagrange.Neville;
import lagrange.Neville.Method;
import org.junit.jupiter.api.Test;

/** The function plot's explanations driven by keys: the cycle of 'e', what each says, when each is made again. */
class ExplanationsTest {

    private final FunctionPlot plot = new FunctionPlot(600, 600);
    private final Explanations explanations = plot.explanations();

    private void keys(String typed) {
        for (char key : typed.toCharArray()) {
            plot.key(key, 0, 0);
        }
    }

    @Test
    void eCyclesOffKeyIdeaUniquenessRecursiveIterativeOff() {
        assertEquals(Explanation.OFF, explanations.shown());
        Explanation[] cycle = {Explanation.KEY_IDEA, Explanation.UNIQUENESS, Explanation.RECURSIVE,
            Explanation.ITERATIVE, Explanation.OFF, Explanation.KEY_IDEA};
        for (Explanation expected : cycle) {
            keys(",,e");
            assertEquals(expected, explanations.shown());
            keys("..");
        }
        keys("E");
        assertEquals(Explanation.UNIQUENESS, explanations.shown(), "E acts as e");
    }

    @Test
    void theKeyIdeaWithOtherThanThreePointsSaysSoAndTheOthersDoNot() {
        keys("e");
        assertEquals(Explanations.NEEDS_THREE + " (n = 5 now)", plot.message());
        assertEquals(plot.message(), explanations.problem());
        keys(",,");
        assertEquals("", explanations.problem(), "three points: the key idea has what it needs");
        keys("e");
        assertEquals("", plot.message());
        keys(",");
        assertEquals("", explanations.problem(), "uniqueness works with any n");
        keys("ee");
        assertEquals("", explanations.problem(), "off says nothing");
    }

    @Test
    void twoPointsOnOneTHaveNoExplanationAndSayWhy() {
        plot.press(100, 300);
        plot.drag(200, 300); // point 1 onto point 2's t
        plot.release();
        keys("ee");
        assertTrue(explanations.problem().startsWith("no curve: points 1 and 2"), explanations.problem());
    }

    /** The models are the core's numbers at the plot's constraints and its probe t*. */
    @Test
    void theModelsFollowTheConstraintsAndTheProbe() {
        double[] ts = {10, 100, 200, 400, 590};
        double[] ys = {500, 300, 200, 400, 300};
        plot.hover(321, 0);
        assertEquals(321, explanations.probe());
        assertEquals(Neville.recursive(ts, ys, 321), explanations.recursion().value());
        assertEquals(31, explanations.recursion().calls());
        assertEquals(Neville.iterative(ts, ys, 321), explanations.iteration().value());
        assertEquals(600, explanations.uniqueness().samples());
        keys(",,");
        KeyIdea idea = explanations.keyIdea();
        assertEquals(Neville.iterative(new double[] {10, 100, 200}, new double[] {500, 300, 200}, 250), idea.r(250), 1e-9);
        assertEquals(7, explanations.recursion().calls(), "three points now: 2^3 - 1");
    }

    /** Nothing is computed again without a change; the traces follow the probe, the curves only the constraints. */
    @Test
    void eachModelIsMadeAgainOnlyWhenWhatItDependsOnChanged() {
        keys(",,");
        KeyIdea idea = explanations.keyIdea();
        Uniqueness check = explanations.uniqueness();
        RecursionTrace recursion = explanations.recursion();
        IterationTrace iteration = explanations.iteration();
        assertSame(idea, explanations.keyIdea());
        assertSame(check, explanations.uniqueness());
        assertSame(recursion, explanations.recursion());
        assertSame(iteration, explanations.iteration());
        plot.hover(123, 0);
        assertSame(idea, explanations.keyIdea(), "the probe moved: the curves stay");
        assertSame(check, explanations.uniqueness());
        assertNotSame(recursion, explanations.recursion(), "the traces run again at the new t*");
        assertNotSame(iteration, explanations.iteration());
        recursion = explanations.recursion();
        iteration = explanations.iteration();
        plot.press(100, 300);
        plot.drag(100, 250);
        assertNotSame(idea, explanations.keyIdea(), "a point moved: all of them");
        assertNotSame(check, explanations.uniqueness());
        assertNotSame(recursion, explanations.recursion());
        assertNotSame(iteration, explanations.iteration());
        assertEquals(250, explanations.keyIdea().g(100));
    }

    /** Each model checks for itself whether it is out of date, whichever is asked first. */
    @Test
    void eachModelIsOutOfDateOnItsOwn() {
        Uniqueness check = explanations.uniqueness();
        IterationTrace iteration = explanations.iteration();
        plot.hover(200, 0);
        assertNotSame(iteration, explanations.iteration(), "asked first after the probe moved");
        plot.press(100, 300);
        plot.drag(100, 250);
        assertNotSame(check, explanations.uniqueness(), "asked first after an edit");
    }

    @Test
    void offHasNoProblemEvenWithoutACurve() {
        plot.press(100, 300);
        plot.drag(200, 300);
        plot.release();
        assertEquals(Explanation.OFF, explanations.shown());
        assertEquals("", explanations.problem());
        keys("ee");
        assertTrue(!explanations.problem().isEmpty());
    }

    @Test
    void aFileSetsTheExplanationAndOlderFilesTurnItOff() {
        List<PlotState.Constraint> three = List.of(new PlotState.Constraint(10, 500), new PlotState.Constraint(100, 300),
                new PlotState.Constraint(200, 200));
        assertEquals("", plot.restore(new PlotState(three, 3, -1, Method.ITERATIVE, Optional.empty(), Explanation.RECURSIVE)));
        assertEquals(Explanation.RECURSIVE, explanations.shown());
        assertEquals(7, explanations.recursion().calls());
        assertEquals("", plot.restore(new PlotState(three, 3, -1, Method.ITERATIVE, Optional.empty())));
        assertEquals(Explanation.OFF, explanations.shown());
        assertThrows(IllegalArgumentException.class,
                () -> new PlotState(three, 3, -1, Method.ITERATIVE, Optional.empty(), null));
        String refused = plot.restore(new PlotState(List.of(new PlotState.Constraint(10, 500)), 2, -1, Method.ITERATIVE,
                Optional.empty(), Explanation.UNIQUENESS));
        assertTrue(!refused.isEmpty(), "a refused file");
        assertEquals(Explanation.OFF, explanations.shown(), "changes nothing");
    }

    @Test
    void theLabelsAreTheSnapshotsNames() {
        assertEquals(List.of("key idea", "uniqueness", "recursive", "iterative"), Explanation.LABELS);
        for (Explanation explanation : Explanation.values()) {
            assertEquals(explanation, Explanation.of(explanation.label()));
        }
        assertEquals("off", Explanation.OFF.label());
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> Explanation.of("Key Idea"));
        assertEquals("explain is \"Key Idea\": it must be one of [key idea, uniqueness, recursive, iterative]", e.getMessage());
    }

    @Test
    void theHelpNamesTheKey() {
        assertTrue(plot.help().contains("e: explain"), plot.help());
    }
}
