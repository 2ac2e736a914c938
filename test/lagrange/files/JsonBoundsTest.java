package lagrange.files;

import static org.junit.jupiter.api.Assertions.assertDoesNotThrow;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.junit.jupiter.api.Test;

/** The bounds a JSON text keeps before it is parsed, each at its edge: the most passes, one more is named. */
class JsonBoundsTest {

    private static String refusal(String json) {
        ReadProblem problem = assertThrows(ReadProblem.class, () -> JsonBounds.check(json));
        assertEquals("", problem.field());
        return problem.getMessage();
    }

    @Test
    void nestingIsBounded() {
        String twenty = "[".repeat(20) + "]".repeat(20);
        assertDoesNotThrow(() -> JsonBounds.check(twenty));
        assertDoesNotThrow(() -> JsonBounds.check("{\"a\": " + "[".repeat(19) + "]".repeat(19) + "}"));
        assertEquals("nests deeper than 20 levels of [ ] and { }, the most a file may (at character 20)",
                refusal("[".repeat(21)));
        assertEquals("nests deeper than 20 levels of [ ] and { }, the most a file may (at character 20)",
                refusal("{".repeat(21)));
        // closing brackets bring the depth back down; a stray one does not take it below zero
        assertDoesNotThrow(() -> JsonBounds.check(("[".repeat(20) + "]".repeat(21)).repeat(3)));
        assertEquals("nests deeper than 20 levels of [ ] and { }, the most a file may (at character 61)",
                refusal("]" + "[".repeat(20) + "]".repeat(20) + "[".repeat(21)));
    }

    @Test
    void bracketsInsideTextsAreText() {
        assertDoesNotThrow(() -> JsonBounds.check("{\"a\": \"" + "[{".repeat(100) + "\\\"\"}"));
        // an escaped quote does not end the text
        assertDoesNotThrow(() -> JsonBounds.check("\"\\\"" + "[".repeat(21) + "\""));
    }

    @Test
    void textsAreBounded() {
        assertDoesNotThrow(() -> JsonBounds.check("{\"t\": \"" + "x".repeat(10_000) + "\"}"));
        assertEquals("has a text longer than 10,000 characters, the most a file may hold (the text at character 6)",
                refusal("{\"t\": \"" + "x".repeat(10_001) + "\"}"));
        // an escape counts as the characters it is written with, and the text need not be closed
        assertEquals("has a text longer than 10,000 characters, the most a file may hold (the text at character 0)",
                refusal("\"" + "\\n".repeat(5_001)));
        assertDoesNotThrow(() -> JsonBounds.check("\"" + "\\n".repeat(5_000) + "\""));
    }

    @Test
    void itemsAreBounded() {
        assertDoesNotThrow(() -> JsonBounds.check("[" + "0,".repeat(999) + "0]"));
        assertEquals("has an array or object of more than 1,000 items, the most a file may hold (at character 2000)",
                refusal("[" + "0,".repeat(1000) + "0]"));
        // each array counts its own items: two of 1,000 in one are fine
        String thousand = "[" + "0,".repeat(999) + "0]";
        assertDoesNotThrow(() -> JsonBounds.check("[" + thousand + "," + thousand + "]"));
        // commas at the top level, outside any array, are the parser's to refuse
        assertDoesNotThrow(() -> JsonBounds.check(",".repeat(2000)));
    }

    @Test
    void numbersAndWordsAreBounded() {
        assertDoesNotThrow(() -> JsonBounds.check("[" + "1".repeat(100) + ", " + "2".repeat(100) + "]"));
        assertEquals("has a number or word longer than 100 characters (at character 1)",
                refusal("[" + "1".repeat(101) + "]"));
        assertDoesNotThrow(() -> JsonBounds.check("{\"a\":" + "1".repeat(100) + ",\"b\":\"x\"," + "2".repeat(100) + "}"));
        assertDoesNotThrow(() -> JsonBounds.check("[" + "1".repeat(100) + "[" + "1".repeat(100) + "]]"));
        assertDoesNotThrow(() -> JsonBounds.check("[" + "1".repeat(100) + "]" + "1".repeat(100)));
        assertDoesNotThrow(() -> JsonBounds.check("\"\"" + "1".repeat(100) + "\"\"" + "1".repeat(100)));
        assertDoesNotThrow(() -> JsonBounds.check("{" + "1".repeat(100) + "}" + "1".repeat(100)));
    }
}
