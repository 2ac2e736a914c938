package lagrange.animation;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Combinators;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;

class AnimationModelPropertiesTest {

    /** One input, as the window would pass it. */
    record Event(String kind, double x, double y, char key) {

        void sendTo(AnimationModel model) {
            switch (kind) {
                case "press" -> model.press(x, y);
                case "drag" -> model.drag(x, y);
                case "release" -> model.release();
                case "key" -> model.key(key, x, y);
                default -> model.advance(Math.abs(x) / 600); // up to about a second
            }
        }
    }

    @Provide
    Arbitrary<List<Event>> events() {
        // a little outside the window too, as a drag past its edge reports
        Arbitrary<Double> coordinate = Arbitraries.doubles().between(-50, 650);
        Arbitrary<Character> key = Arbitraries.of(' ', 'g', '+', '=', '-', 'c', 'a', 'A', '[', ']', '\b', '\u007f',
                '0', '1', '2', '3', '9', 'z', 'p');
        Arbitrary<String> kind = Arbitraries.of("press", "drag", "drag", "release", "key", "key", "key", "advance");
        return Combinators.combine(kind, coordinate, coordinate, key).as(Event::new).list().ofMaxSize(80);
    }

    @Property(tries = 300)
    void randomEventsKeepEveryRule(@ForAll("events") List<Event> events) {
        AnimationModel model = new AnimationModel(600, 600);
        for (Event event : events) {
            event.sendTo(model);
            List<Keyframe> keyframes = model.keyframes();
            assertTrue(keyframes.size() <= KeyframeTrack.MAX_KEYFRAMES);
            assertTrue(model.selected() >= -1 && model.selected() < keyframes.size(), "selected " + model.selected());
            for (int i = 0; i < keyframes.size(); i++) {
                Keyframe keyframe = keyframes.get(i);
                Keyframe.userMade(keyframe.time(), keyframe.x(), keyframe.y(), keyframe.radius(),
                        keyframe.red(), keyframe.green(), keyframe.blue(), keyframe.angle());
                assertTrue(keyframe.radius() >= KeyframeTrack.MIN_RADIUS);
                assertTrue(keyframe.x() >= 0 && keyframe.x() <= 600 && keyframe.y() >= 0 && keyframe.y() <= 600);
                assertTrue(i == 0 ? keyframe.time() >= 0 : keyframes.get(i - 1).time() < keyframe.time(),
                        "times at or after 0 and increasing");
                assertEquals(Math.round(keyframe.time() * 10) / 10.0, keyframe.time(), 0, "times on the grid");
            }
            assertTrue(model.time() >= model.firstTime() && model.time() <= model.lastTime(), "time " + model.time());
            assertEquals(keyframes.isEmpty(), model.pose().isEmpty());
            assertTrue(!keyframes.isEmpty() || !model.message().isEmpty(), "an empty animation says what to do");
            assertEquals(keyframes, model.blend().keyframes());
        }
    }
}
