package lagrange.files;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;

/** The program's one JSON writer and reader: what a snapshot's text looks like, and that it reads back. */
class JsonTest {

    @Test
    void aSnapshotIsWrittenIndentedInItsFieldsOrderWithWholeNumbersWithoutAPoint() {
        JsonObject json = new JsonObject().put("mode", "function plot").put("n", 5).put("t", 0.25)
                .put("big", 1e308).put("shown", true).put("none", null)
                .put("list", List.of(1.0, new JsonObject().put("x", -3))).put("empty", List.of())
                .put("object", new JsonObject());
        assertEquals("""
                {
                  "mode": "function plot",
                  "n": 5,
                  "t": 0.25,
                  "big": 1.0E308,
                  "shown": true,
                  "none": null,
                  "list": [
                    1,
                    {
                      "x": -3
                    }
                  ],
                  "empty": [],
                  "object": {}
                }""", json.toString());
    }

    @Test
    void whatIsWrittenReadsBackToTheSameTree() throws ReadProblem {
        JsonObject json = new JsonObject().put("text", "a \"quoted\" \\ line\nand\ttab \u0001 \u2028 é")
                .put("numbers", new double[] {0.1, -0, 12345678901.0, 1e-7});
        Object tree = Json.parse(json.toString());
        assertEquals(json.tree(), tree);
        assertTrue(json.toString().contains("\\u0001") && json.toString().contains("\\u2028"), json.toString());
        assertEquals(Arrays.asList(0.1, 0.0, 12345678901.0, 1e-7), ((Map<?, ?>) tree).get("numbers"));
    }

    @Test
    void aNumberJsonCannotHoldIsRefusedByName() {
        assertEquals("JSON has no number NaN",
                assertThrows(IllegalArgumentException.class, () -> new JsonObject().put("x", Double.NaN)).getMessage());
        assertThrows(IllegalArgumentException.class, () -> new JsonObject().put("x", List.of(Double.POSITIVE_INFINITY)));
        assertThrows(IllegalArgumentException.class, () -> Json.write(Map.of("x", Double.NEGATIVE_INFINITY)));
        assertEquals("no JSON value: Object", assertThrows(IllegalArgumentException.class,
                () -> Json.write(List.of(new Object()))).getMessage());
    }

    @Test
    void fieldsAreGotReplacedInPlaceAndRemoved() {
        JsonObject json = new JsonObject().put("a", 1).put("b", 2).put("a", 3);
        assertEquals(3.0, json.get("a"));
        assertEquals(List.of("a", "b"), List.copyOf(json.tree().keySet()));
        assertTrue(json.has("b"));
        json.remove("b");
        assertFalse(json.has("b"));
        assertNull(json.get("b"));
        assertThrows(UnsupportedOperationException.class, () -> json.tree().put("c", 1.0));
    }

    @Test
    void aTextIsHeldToTheBoundsBeforeItIsParsed() {
        String deep = "[".repeat(JsonBounds.MAX_DEPTH + 1) + "]".repeat(JsonBounds.MAX_DEPTH + 1);
        ReadProblem problem = assertThrows(ReadProblem.class, () -> Json.parse(deep));
        assertTrue(problem.getMessage().startsWith("nests deeper than 20"), problem.getMessage());
        assertEquals("is not valid JSON at character 2: a value expected",
                assertThrows(ReadProblem.class, () -> Json.parse("[,]")).getMessage());
    }

    @Test
    void eachValueIsSaidInWords() {
        assertEquals("an array", Json.kind(List.of()));
        assertEquals("an object", Json.kind(Map.of()));
        assertEquals("the number 3", Json.kind(3.0));
        assertEquals("true", Json.kind(true));
        assertEquals("null", Json.kind(null));
    }
}
