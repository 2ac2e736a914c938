package lagrange.view;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import lagrange.animation.AnimationModel;
import lagrange.curve.SubdivisionCurve;
import lagrange.mode.Mode;
import lagrange.plot.FunctionPlot;
import lagrange.sketch.Console;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Combinators;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;

/**
 * Every snapshot the views write opens again to the same state: a mode driven into a random
 * state by events, snapped, written to a file and opened into a fresh window's views, snaps to
 * the very same JSON. The one state refused is a plot whose constraints share a t, which a drag
 * can make and the file's rules forbid: it is refused by name, and changes nothing.
 */
class OpenRoundTripPropertiesTest {

    /** kind 0 press, 1 drag, 2 release, 3 key, 4 time goes on by x / 100 s, 5 hover, 6 an arrow key. */
    record Event(int kind, double x, double y, char key) {
        void sendTo(Mode mode) {
            switch (kind) {
                case 0 -> mode.press(x, y);
                case 1 -> mode.drag(x, y);
                case 2 -> mode.release();
                case 3 -> mode.key(key, x, y);
                case 5 -> mode.hover(x, y);
                case 6 -> mode.arrow(Mode.Arrow.values()[Math.floorMod((int) x, Mode.Arrow.values().length)]);
                default -> mode.advance(Math.abs(x) / 100);
            }
        }
    }

    private static final Arbitrary<Character> KEYS = Arbitraries.of(
            '0', '1', '2', '3', '9', 'r', 'i', 'R', 'r', ',', '.', '.', ' ', '\b',
            '+', '-', 'c', 'a', 'A', '[', ']', 'g', 'v', 'u', 'j', 'G', 'f', 'F', 'e', 't');

    @Provide
    Arbitrary<List<Event>> events() {
        Arbitrary<Double> coordinate = Arbitraries.integers().between(-50, 650).map(Integer::doubleValue);
        return Combinators.combine(Arbitraries.of(0, 0, 1, 2, 3, 3, 3, 4, 5, 6), coordinate, coordinate, KEYS)
                .as(Event::new).list().ofMaxSize(40);
    }

    /** A fresh window's four views. */
    private static List<View> views() {
        return new OpenerTest().views;
    }

    private static void roundTrip(int index, List<Event> events) throws IOException {
        List<View> saved = views();
        events.forEach(e -> e.sendTo(saved.get(index).mode()));
        String json = saved.get(index).snapshot().toString();
        Path file = Files.createTempFile("lagrange-round-trip-", ".json");
        try {
            Files.writeString(file, json, StandardCharsets.UTF_8);
            List<View> reopened = views();
            Console.Said<Opener.Opened> said = Console.capture(() -> new Opener(file.getParent().resolve("none").toFile(),
                    file.getParent().resolve("none").toFile(), reopened).open(file.toFile()));
            Opener.Opened opened = said.value();
            // about 1 in 20 random plots: drags pushed two points onto one edge
            if (index == 0 && sharesT((FunctionPlot) saved.get(0).mode())) {
                assertEquals(-1, opened.view());
                assertTrue(opened.message().contains("have the same t"), opened.message());
                assertEquals(opened.message() + System.lineSeparator(), said.printed(), "said on the console too");
                return;
            }
            assertEquals(index, opened.view(), opened.message());
            assertEquals("", said.printed());
            assertEquals(json, reopened.get(index).snapshot().toString());
        } finally {
            Files.delete(file);
        }
    }

    private static boolean sharesT(FunctionPlot plot) {
        Set<Double> ts = new HashSet<>();
        for (int i = 0; i < plot.count(); i++) {
            ts.add(plot.t(i));
        }
        return ts.size() < plot.count();
    }

    @Property(tries = 300)
    void aPlotOpensAsItWasSnapped(@ForAll("events") List<Event> events) throws IOException {
        roundTrip(0, events);
    }

    @Property(tries = 300)
    void aCurveOpensAsItWasSnapped(@ForAll("events") List<Event> events) throws IOException {
        roundTrip(1, events);
    }

    @Property(tries = 300)
    void anAnimationOpensAsItWasSnapped(@ForAll("events") List<Event> events) throws IOException {
        roundTrip(2, events);
    }

    /** Presses and drags land on samples often enough: the mode starts with 11 of them across the plot. */
    @Property(tries = 300)
    void functionSamplesOpenAsTheyWereSnapped(@ForAll("events") List<Event> events) throws IOException {
        roundTrip(3, events);
    }

    @Property(tries = 50)
    void theModelsStateBehindTheJsonIsTheSameToo(@ForAll("events") List<Event> events) throws IOException {
        List<View> saved = views();
        events.forEach(e -> e.sendTo(saved.get(2).mode()));
        AnimationModel before = (AnimationModel) saved.get(2).mode();
        List<View> reopened = views();
        Path file = Files.createTempFile("lagrange-round-trip-", ".json");
        try {
            Files.writeString(file, saved.get(2).snapshot().toString(), StandardCharsets.UTF_8);
            new Opener(file.toFile(), file.toFile(), reopened).open(file.toFile());
        } finally {
            Files.delete(file);
        }
        AnimationModel after = (AnimationModel) reopened.get(2).mode();
        assertEquals(before.keyframes(), after.keyframes());
        assertEquals(before.pose(), after.pose(), "the disk drawn at the current time");
        assertEquals(before.path().size(), after.path().size());
        SubdivisionCurve unused = (SubdivisionCurve) reopened.get(1).mode();
        assertEquals(0, unused.size(), "the other modes untouched");
    }
}
