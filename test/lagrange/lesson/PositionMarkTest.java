package lagrange.lesson;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/** {position at T} in a reveal: the particle's place at T by Neville on the page's keyframes, with its weights. */
class PositionMarkTest {

    /** Practice problem 2's keyframes: A at 0 s, B at 1 s, C at 2 s. */
    private static final Map<String, Object> PARABOLA = Map.of("keyframes", List.of(
            keyframe(0, 100, 420), keyframe(1, 300, 150), keyframe(2, 500, 420)));

    private static Map<String, Object> keyframe(double time, double x, double y) {
        return Map.of("time", time, "x", x, "y", y, "radius", 20.0);
    }

    @Test
    void practiceTwoAtHalfASecond() {
        // weights at t = 0.5 over 0, 1, 2: (t-1)(t-2)/2 = 3/8, t(2-t) = 3/4, t(t-1)/2 = -1/8;
        // x = 3/8 100 + 3/4 300 - 1/8 500 = 200, y = 3/8 420 + 3/4 150 - 1/8 420 = 217.5
        assertEquals("At t = 0.5: weights (3, 6, -1)/8 on A, B, C: P(0.5) = (200, 217.5).",
                PositionMark.fill("At t = 0.5: {position at 0.5}.", PARABOLA));
    }

    @ParameterizedTest
    @CsvSource({
        // at a keyframe's time the particle is on it, with weight 1 on it alone
        "0, 'weights (1, 0, 0) on A, B, C: P(0) = (100, 420)'",
        "2, 'weights (0, 0, 1) on A, B, C: P(2) = (500, 420)'",
        // x(t) = 100 + 200 t is linear, y(t) = 420 - 540 t + 270 t^2: y(1.5) = 217.5, y(-1) = 1230
        "1.5, 'weights (-1, 6, 3)/8 on A, B, C: P(1.5) = (400, 217.5)'",
        "-1, 'weights (3, -3, 1) on A, B, C: P(-1) = (-100, 1230)'",
        // no small fractions at t = 0.3333: the weights are written to 4 digits, the position to 2 decimals
        "0.3333, 'weights (0.5556, 0.5555, -0.1111) on A, B, C: P(0.3333) = (166.66, 270.01)'"
    })
    void theMarkIsThePolynomialThroughTheKeyframes(String time, String expected) {
        assertEquals(expected, PositionMark.fill("{position at " + time + "}", PARABOLA));
    }

    @Test
    void everyMarkIsFilledAndOtherTextStaysAsWritten() {
        assertEquals("P(0) = weights (1, 0, 0) on A, B, C: P(0) = (100, 420); $1 \\ {weights} {position at x}",
                PositionMark.fill("P(0) = {position at 0}; $1 \\ {weights} {position at x}", PARABOLA));
        assertEquals("no mark", PositionMark.fill("no mark", Map.of()));
    }

    @Test
    void twoKeyframesAreEnoughForALine() {
        // practice 1: A at 0 s, B at 2 s, halfway at 1 s
        assertEquals("weights (1, 1)/2 on A, B: P(1) = (300, 285)", PositionMark.fill("{position at 1}",
                Map.of("keyframes", List.of(keyframe(0, 100, 420), keyframe(2, 500, 150)))));
    }

    @Test
    void withoutTwoUsableKeyframesTheMarkSaysWhy() {
        String why = "(the position needs two or more keyframes, each with a time, x and y)";
        assertEquals(why, PositionMark.fill("{position at 1}", Map.of()));
        assertEquals(why, PositionMark.fill("{position at 1}", List.of()));
        assertEquals(why, PositionMark.fill("{position at 1}", Map.of("keyframes", List.of(keyframe(0, 1, 2)))));
        assertEquals(why, PositionMark.fill("{position at 1}", Map.of("keyframes", "none")));
        assertEquals(why, PositionMark.fill("{position at 1}", Map.of("keyframes", List.of(keyframe(0, 1, 2), "B"))));
        assertEquals(why, PositionMark.fill("{position at 1}",
                Map.of("keyframes", List.of(keyframe(0, 1, 2), Map.of("time", 1.0, "x", 3.0)))));
    }

    @Test
    void twoKeyframesAtOneTimeHaveNoPosition() {
        String filled = PositionMark.fill("{position at 1}",
                Map.of("keyframes", List.of(keyframe(0, 1, 2), keyframe(0, 3, 4))));
        assertTrue(filled.startsWith("(no position: ts[0] and ts[1] are equal"), filled);
    }

    @Test
    void beyondTwentySixKeyframesTheNamesGoOn() {
        List<Object> keyframes = new java.util.ArrayList<>();
        for (int i = 0; i < 28; i++) {
            keyframes.add(keyframe(i, 10 * i, 5));
        }
        String filled = PositionMark.fill("{position at 27}", Map.of("keyframes", keyframes));
        assertTrue(filled.contains(" Y, Z, K26, K27: P(27) = (270, 5)"), filled);
    }
}
