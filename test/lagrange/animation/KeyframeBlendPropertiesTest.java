package lagrange.animation;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import lagrange.Neville;
import lagrange.animation.KeyframeBlend.Scheme;
import lagrange.animation.KeyframeBlend.Span;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Combinators;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import net.jqwik.api.constraints.DoubleRange;

class KeyframeBlendPropertiesTest {

    /**
     * 1 to 8 user-made keyframes, times strictly increasing with gaps of 0.1 to 3 s (the time
     * field of each generated keyframe is first its gap, then summed).
     */
    @Provide
    Arbitrary<List<Keyframe>> keyframes() {
        Arbitrary<Keyframe> spaced = Combinators.combine(
                Arbitraries.doubles().between(0.1, 3),
                Arbitraries.doubles().between(0, 600),
                Arbitraries.doubles().between(0, 600),
                Arbitraries.doubles().between(5, 100),
                Arbitraries.doubles().between(0, 255),
                Arbitraries.doubles().between(0, 255),
                Arbitraries.doubles().between(0, 255),
                Arbitraries.doubles().between(-10, 10)).as(Keyframe::new);
        return spaced.list().ofMinSize(1).ofMaxSize(8).map(gaps -> {
            List<Keyframe> timed = new ArrayList<>();
            double time = -1;
            for (Keyframe gap : gaps) {
                time += gap.time();
                timed.add(gap.withTime(time));
            }
            return timed;
        });
    }

    @Property
    void everyAttributeEqualsTheKeyframesExactlyAtItsTime(
            @ForAll("keyframes") List<Keyframe> keyframes, @ForAll Scheme scheme) {
        KeyframeBlend blend = new KeyframeBlend(keyframes, scheme);
        for (Keyframe keyframe : keyframes) {
            Keyframe pose = blend.poseAt(keyframe.time()).orElseThrow();
            for (Keyframe.Attribute attribute : Keyframe.Attribute.values()) {
                assertEquals(attribute.of(keyframe), attribute.of(pose), 0, attribute.name());
            }
        }
    }

    @Property
    void everyAttributeIsNevillesValueOverTheSupport(
            @ForAll("keyframes") List<Keyframe> keyframes, @ForAll Scheme scheme,
            @ForAll @DoubleRange(min = 0, max = 1) double fraction) {
        KeyframeBlend blend = new KeyframeBlend(keyframes, scheme);
        double first = keyframes.get(0).time();
        double last = keyframes.get(keyframes.size() - 1).time();
        // first + 1 * (last - first) may round past last, where the blend clamps
        double t = Math.min(last, first + fraction * (last - first));
        Span span = expectedSupport(keyframes, scheme, t);
        assertEquals(span, blend.support(t));
        Keyframe pose = blend.poseAt(t).orElseThrow();
        double[] ts = keyframes.subList(span.first(), span.last() + 1).stream().mapToDouble(Keyframe::time).toArray();
        for (Keyframe.Attribute attribute : Keyframe.Attribute.values()) {
            double[] values = keyframes.subList(span.first(), span.last() + 1).stream()
                    .mapToDouble(attribute::of).toArray();
            double expected = Neville.iterative(ts, values, t);
            // the same evaluation on the same numbers: equal to the last bit
            assertEquals(expected, attribute.of(pose), 0, attribute.name());
        }
    }

    @Property
    void drawablePosesKeepTheirRanges(
            @ForAll("keyframes") List<Keyframe> keyframes, @ForAll Scheme scheme,
            @ForAll @DoubleRange(min = -5, max = 30) double t) {
        Keyframe pose = new KeyframeBlend(keyframes, scheme).drawablePoseAt(t).orElseThrow();
        assertTrue(pose.radius() >= 0, "radius " + pose.radius());
        for (double channel : new double[] {pose.red(), pose.green(), pose.blue()}) {
            assertTrue(channel >= 0 && channel <= 255, "channel " + channel);
        }
    }

    @Property
    void thePathIsThePoseAtEachSampleTime(@ForAll("keyframes") List<Keyframe> keyframes, @ForAll Scheme scheme) {
        KeyframeBlend blend = new KeyframeBlend(keyframes, scheme);
        PathSamples path = blend.samplePath(50);
        assertEquals(keyframes.size() == 1 ? 1 : 50, path.size());
        for (int i = 0; i < path.size(); i++) {
            Keyframe pose = blend.poseAt(path.time(i)).orElseThrow();
            assertEquals(pose.x(), path.x(i), 0);
            assertEquals(pose.y(), path.y(i), 0);
            assertTrue(i == 0 || path.time(i - 1) < path.time(i), "times increase");
        }
    }

    /** The spec of the support, by a plain scan: all keyframes, or the bracketing interval and one on each side. */
    private static Span expectedSupport(List<Keyframe> keyframes, Scheme scheme, double t) {
        int last = keyframes.size() - 1;
        if (scheme == Scheme.GLOBAL) {
            return new Span(0, last);
        }
        int interval = 0;
        while (interval + 1 < last && keyframes.get(interval + 1).time() <= t) {
            interval++;
        }
        return new Span(Math.max(0, interval - 1), Math.min(last, interval + 2));
    }
}
