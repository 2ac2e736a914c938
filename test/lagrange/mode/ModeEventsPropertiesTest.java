package lagrange.mode;

import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.function.Consumer;
import lagrange.Subdivision;
import lagrange.animation.AnimationModel;
import lagrange.curve.Scheme;
import lagrange.curve.SubdivisionCurve;
import lagrange.plot.FunctionPlot;
import lagrange.samples.FunctionSamples;
import lagrange.samples.SampledPolynomial;
import lagrange.samples.SamplesFrame;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Combinators;
import net.jqwik.api.Example;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import net.jqwik.api.Tuple;

/**
 * Any sequence of gestures, even off the window, leaves each mode drawable: no throw, no NaN.
 * A gesture is what a hand does: press, then keys and drags interleaved while the button is
 * held, then (usually) release. Keys while the button is down are where drags have crashed.
 */
class ModeEventsPropertiesTest {

    /** One event: kind 0 press, 1 drag, 2 release, 3 key, 4 TAB (the window releases); at (x, y). */
    record Event(int kind, double x, double y, char key) {
        void sendTo(Mode mode) {
            switch (kind) {
                case 0 -> mode.press(x, y);
                case 1 -> mode.drag(x, y);
                case 2, 4 -> mode.release();
                default -> mode.key(key, x, y);
            }
        }
    }

    /** Every key some mode knows, and one none does. */
    private static final Arbitrary<Character> KEYS = Arbitraries.of(
            '0', '1', '2', '3', '4', '5', '9', 'r', 'i', 'R', 's', 'S', ',', '.', ' ', '\b', (char) 127,
            '+', '=', '-', 'c', 'C', 'e', 'E', 'a', 'A', '[', ']', 'g', 'j', 'u', 'x', 'f', 'I', 't', 'T');

    @Provide
    Arbitrary<List<Event>> gestures() {
        // the window is 600 x 600; the mouse may be dragged beyond it
        Arbitrary<Double> coordinate = Arbitraries.integers().between(-100, 700).map(Integer::doubleValue);
        Arbitrary<Event> held = Combinators.combine(Arbitraries.of(1, 1, 3, 3, 4), coordinate, coordinate, KEYS)
                .as(Event::new);
        Arbitrary<List<Event>> gesture = Combinators.combine(coordinate, coordinate, held.list().ofMaxSize(6),
                Arbitraries.of(true, true, false)).as((x, y, whileHeld, release) -> {
                    List<Event> events = new ArrayList<>();
                    events.add(new Event(0, x, y, ' '));
                    events.addAll(whileHeld);
                    if (release) {
                        events.add(new Event(2, x, y, ' '));
                    }
                    return events;
                });
        Arbitrary<List<Event>> keysAlone = Combinators.combine(coordinate, coordinate, KEYS)
                .as((x, y, key) -> List.of(new Event(3, x, y, key)));
        return Arbitraries.frequencyOf(
                        Tuple.of(3, gesture), Tuple.of(1, keysAlone))
                .list().ofMaxSize(25)
                .map(lists -> lists.stream().flatMap(List::stream).toList());
    }

    private static void check(Mode mode, List<Event> events, Consumer<Mode> drawable) {
        for (Event e : events) {
            e.sendTo(mode);
            assertNotNull(mode.message());
            drawable.accept(mode);
        }
    }

    private static void drawablePlot(Mode mode) {
        FunctionPlot plot = (FunctionPlot) mode;
        double[] curve = plot.curve();
        if (curve == null) {
            assertTrue(plot.message().contains("no curve"), plot.message());
        } else {
            for (double y : curve) {
                assertTrue(Double.isFinite(y));
            }
        }
        assertTrue(plot.n() >= 1 && plot.n() <= plot.count() && plot.count() <= FunctionPlot.MAX_CONSTRAINTS);
        assertTrue(plot.selected() >= -1 && plot.selected() < plot.n(), "selected " + plot.selected());
    }

    @Property(tries = 1000)
    void theFunctionPlotAlwaysHasAFiniteCurveOrSaysWhyNot(@ForAll("gestures") List<Event> events) {
        check(new FunctionPlot(600, 600), events, ModeEventsPropertiesTest::drawablePlot);
    }

    /** The crash the property above found one run in two: point 4 held, ',' hides it, a move. */
    @Example
    void hidingTheHeldPointThenMovingCrashesNothing() {
        check(new FunctionPlot(600, 600), List.of(new Event(0, 590, 300, ' '), new Event(3, 590, 300, ','),
                new Event(1, 300, 100, ' ')), ModeEventsPropertiesTest::drawablePlot);
    }

    /**
     * Finite, and, though a drag refines only near the dragged point, to the bit the refinement
     * of all the points as they are now; the J-spline too, when shown.
     */
    @Property(tries = 1000)
    void theSubdivisionCurveIsAlwaysFiniteAndTheWholeRefinement(@ForAll("gestures") List<Event> events) {
        check(new SubdivisionCurve(600, 600), events, mode -> {
            SubdivisionCurve curve = (SubdivisionCurve) mode;
            for (double[] p : curve.refined()) {
                assertTrue(Double.isFinite(p[0]) && Double.isFinite(p[1]));
            }
            assertTrue(curve.levels() >= 0 && curve.levels() <= Subdivision.MAX_LEVELS);
            double[][] clicked = new double[curve.size()][];
            for (int i = 0; i < clicked.length; i++) {
                clicked[i] = new double[] {curve.x(i), curve.y(i)};
            }
            assertTrue(Arrays.deepEquals(Subdivision.refine(clicked, curve.levels(), curve.settings().parametrization()),
                    curve.refined()), "the lecture's curve");
            if (curve.settings().shows(Scheme.J_SPLINE)) {
                assertTrue(Arrays.deepEquals(Subdivision.jSpline(clicked, curve.levels(), curve.settings().s()),
                        curve.curves().points(Scheme.J_SPLINE)), "the J-spline");
            }
        });
    }

    /**
     * Samples drawn inside their panel, a finite polynomial and error, n within 2..40, the
     * recursion within its limit, the figures finite; the held sample one that exists.
     */
    @Property(tries = 1000)
    void theFunctionSamplesAreAlwaysFiniteAndInsideThePlot(@ForAll("gestures") List<Event> events) {
        check(new FunctionSamples(new Area(10, 122, 590, 524)), events, mode -> {
            FunctionSamples samples = (FunctionSamples) mode;
            SampledPolynomial p = samples.polynomial();
            SamplesFrame frame = samples.frame();
            assertTrue(p.n() == samples.n() && p.n() >= FunctionSamples.MIN_NODES && p.n() <= FunctionSamples.MAX_NODES);
            assertTrue(samples.method() == lagrange.Neville.Method.ITERATIVE || p.n() <= FunctionSamples.MAX_RECURSIVE_NODES);
            for (int i = 0; i < p.n(); i++) {
                double y = frame.pixelY(samples.function(), p.datum(i));
                assertTrue(y >= frame.top() - 1e-9 && y <= frame.bottom() + 1e-9, "sample " + i + " at " + y);
            }
            for (int k = 0; k < p.curve().length; k++) {
                assertTrue(Double.isFinite(p.curve()[k]) && Double.isFinite(p.errors()[k]));
                assertTrue(Double.isFinite(frame.errorY(p.errors()[k])));
            }
            assertTrue(Double.isFinite(p.maxError()) && Double.isFinite(p.lebesgue()));
            assertTrue(samples.held() >= -1 && samples.held() < samples.n());
            assertTrue(!samples.status().contains("NaN") && !samples.status().contains("Infinity"), samples.status());
        });
    }

    @Property(tries = 1000)
    void theAnimationAlwaysHasAFinitePose(@ForAll("gestures") List<Event> events) {
        check(new AnimationModel(600, 600), events, mode -> {
            AnimationModel model = (AnimationModel) mode;
            model.pose().ifPresent(pose -> assertTrue(Double.isFinite(pose.x()) && Double.isFinite(pose.y())
                    && Double.isFinite(pose.radius()) && Double.isFinite(pose.angle())));
            assertTrue(model.selected() >= -1 && model.selected() < model.keyframes().size());
        });
    }
}
