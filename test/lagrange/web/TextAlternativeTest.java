package lagrange.web;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.List;
import lagrange.files.JsonObject;
import org.junit.jupiter.api.Test;

class TextAlternativeTest {

    private static JsonObject point(String x, double xValue, String y, double yValue) {
        return new JsonObject().put(x, xValue).put(y, yValue);
    }

    @Test
    void thePlotNamesItsConstraints() {
        JsonObject plot = new JsonObject().put("constraints", List.of(point("t", 10, "y", 500), point("t", 100.25, "y", 299.96)));
        assertEquals("function plot: recursive, n = 2. 2 constraints: (10, 500), (100.3, 300).",
                TextAlternative.of("function plot", "recursive, n = 2", plot));
    }

    @Test
    void theAnimationNamesItsKeyframesAtTheirTimes() {
        JsonObject animation = new JsonObject().put("keyframes", List.of(point("x", 100, "y", 420).put("time", 0.5)));
        assertEquals("animation: playing. 1 keyframe: (100, 420) at 0.5 s.", TextAlternative.of("animation", "playing", animation));
    }

    @Test
    void theCurveNamesItsPointsOrCountsManyAndNone() {
        assertEquals("curve by subdivision. 0 points.", TextAlternative.of("curve by subdivision", "",
                new JsonObject().put("points", List.of())));
        List<JsonObject> many = java.util.stream.IntStream.range(0, 11).mapToObj(i -> point("x", i, "y", i)).toList();
        assertEquals("curve by subdivision: level 3. 11 points.", TextAlternative.of("curve by subdivision", "level 3",
                new JsonObject().put("points", many)));
    }

    @Test
    void theSamplesHaveTheirStatusAlone() {
        assertEquals("function samples: Runge, 11 equispaced nodes, on two lines.", TextAlternative.of("function samples",
                "Runge, 11 equispaced nodes,\non two lines", new JsonObject().put("function", "runge")));
    }
}
