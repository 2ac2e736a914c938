package lagrange;

import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.function.Consumer;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Combinators;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import net.jqwik.api.From;
import net.jqwik.api.constraints.Size;

/** Any sequence of events, even off the window, leaves each point mode drawable: no throw, no NaN. */
class ModeEventsPropertiesTest {

    /** One event: kind 0 press, 1 drag, 2 release, 3 key; at (x, y), with the key. */
    record Event(int kind, double x, double y, char key) {
        void sendTo(Mode mode) {
            switch (kind) {
                case 0 -> mode.press(x, y);
                case 1 -> mode.drag(x, y);
                case 2 -> mode.release();
                default -> mode.key(key, x, y);
            }
        }
    }

    @Provide
    Arbitrary<Event> events() {
        // the window is 600 x 600; the mouse may be dragged beyond it
        Arbitrary<Double> coordinate = Arbitraries.integers().between(-100, 700).map(Integer::doubleValue);
        Arbitrary<Character> keys = Arbitraries.of(
                '0', '1', '2', '5', '9', 'r', 'i', 'R', 's', 'S', ',', '.', ' ', '\b', (char) 127, 'x');
        return Combinators.combine(Arbitraries.integers().between(0, 3), coordinate, coordinate, keys)
                .as(Event::new);
    }

    private static void check(Mode mode, List<Event> events, Consumer<Mode> drawable) {
        for (Event e : events) {
            e.sendTo(mode);
            assertNotNull(mode.message());
            drawable.accept(mode);
        }
    }

    @Property(tries = 300)
    void theFunctionPlotAlwaysHasAFiniteCurveOrSaysWhyNot(@ForAll @Size(max = 80) List<@From("events") Event> events) {
        check(new FunctionPlot(600, 600), events, mode -> {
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
        });
    }

    @Property(tries = 300)
    void theSubdivisionCurveIsAlwaysFinite(@ForAll @Size(max = 80) List<@From("events") Event> events) {
        check(new SubdivisionCurve(600, 600), events, mode -> {
            SubdivisionCurve curve = (SubdivisionCurve) mode;
            for (double[] p : curve.refined()) {
                assertTrue(Double.isFinite(p[0]) && Double.isFinite(p[1]));
            }
            assertTrue(curve.levels() >= 0 && curve.levels() <= Subdivision.MAX_LEVELS);
        });
    }
}
