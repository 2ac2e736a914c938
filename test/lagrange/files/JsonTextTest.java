package lagrange.files;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/** The page's own JSON reader: the tree it gives, and where it says a text stops being JSON. */
class JsonTextTest {

    @Test
    void readsObjectsArraysAndEveryKindOfValue() {
        Object tree = JsonText.parse(" {\"a\": [1, -2.5, 3e2, 0.125E-1], \"b\": {\"c\": true, \"d\": false},"
                + " \"e\": null, \"f\": \"text\", \"g\": {}, \"h\": []}\n");
        Map<String, Object> expected = new LinkedHashMap<>();
        expected.put("a", List.of(1.0, -2.5, 300.0, 0.0125));
        expected.put("b", Map.of("c", true, "d", false));
        expected.put("e", null);
        expected.put("f", "text");
        expected.put("g", Map.of());
        expected.put("h", List.of());
        assertEquals(expected, tree);
        assertEquals(List.copyOf(expected.keySet()), List.copyOf(((Map<?, ?>) tree).keySet()), "in the file's order");
    }

    @Test
    void readsAValueThatIsNoObject() {
        assertEquals(7.0, JsonText.parse("7"));
        assertEquals(List.of(100.0, -0.5, 2.0), JsonText.parse("[1e+2,-5E-1,2]"), "signed exponents");
        assertEquals("x", JsonText.parse("\"x\""));
        assertNull(JsonText.parse(" null "));
        assertEquals(List.of(List.of(), List.of(1.0)), JsonText.parse("[[],[1]]"));
    }

    @Test
    void readsEveryEscape() {
        assertEquals("\" \\ / \b \f \n \r \t \u00e9 \u20ac <", JsonText.parse(
                "\"\\\" \\\\ \\/ \\b \\f \\n \\r \\t \\u00e9 \\u20AC <\""));
    }

    @Test
    void skipsALeadingByteOrderMark() {
        assertEquals(Map.of("a", 1.0), JsonText.parse("\uFEFF{\"a\":1}"));
    }

    @Test
    void aLaterNameWins() {
        assertEquals(Map.of("a", 2.0), JsonText.parse("{\"a\":1,\"a\":2}"));
    }

    @Test
    void readsTheExamplesTheSketchShips() throws IOException {
        Map<?, ?> example = (Map<?, ?>) JsonText.parse(Files.readString(
                Path.of("data", "examples", "4-practice-3-cubic-smoothing.json")));
        assertEquals("function plot", example.get("mode"));
        assertEquals(300.0, example.get("probe"));
        assertEquals(Map.of("t", 100.0, "y", 420.0), ((List<?>) example.get("constraints")).get(0));
    }

    @ParameterizedTest
    @CsvSource(delimiter = '|', quoteCharacter = '`', value = {
        "``                  | 1 | the text ends too soon",
        "`{`                 | 2 | the text ends too soon",
        "`{\"a\" 1}`         | 6 | ':' expected",
        "`{\"a\":1 \"b\":2}` | 8 | '}' expected",
        "`[1 2]`             | 4 | ']' expected",
        "`[1,]`              | 4 | a value expected",
        "`{a:1}`             | 2 | a name in quotes expected",
        "`tru`               | 1 | a value expected",
        "`nul`               | 1 | a value expected",
        "`-`                 | 1 | a value expected",
        "`01`                | 1 | a value expected",
        "`1.`                | 1 | a value expected",
        "`.5`                | 1 | a value expected",
        "`1e`                | 1 | a value expected",
        "`+1`                | 1 | a value expected",
        "`{} x`              | 4 | text after the JSON value",
        "`\"abc`             | 5 | the text ends too soon",
        "`\"a\\qb\"`         | 4 | an unknown escape \\q",
        "`\"\\u12\"`         | 4 | four hex digits expected after \\u, not \"12\"\"",
        "`\"\\u12zz\"`       | 4 | four hex digits expected after \\u, not \"12zz\"",
        "`\"\\u+12a\"`       | 4 | four hex digits expected after \\u, not \"+12a\"",
    })
    void saysWhereTheTextStopsBeingJson(String text, int character, String why) {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> JsonText.parse(text));
        assertEquals("at character " + character + ": " + why, e.getMessage());
    }

    /** A message shows no character a reader cannot see, such as a line break after a backslash. */
    @Test
    void namesAnUnprintableCharacterByItsCode() {
        assertEquals("at character 4: an unknown escape: \\ before U+000D",
                assertThrows(IllegalArgumentException.class, () -> JsonText.parse("\"a\\\rb\"")).getMessage());
        assertEquals("at character 4: four hex digits expected after \\u, not '1' U+0009 '2' '3'",
                assertThrows(IllegalArgumentException.class, () -> JsonText.parse("\"\\u1\t23\"")).getMessage());
    }

    @Test
    void refusesAControlCharacterInAString() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> JsonText.parse("\"a\nb\""));
        assertEquals("at character 3: a control character in a string", e.getMessage());
        assertEquals(" ", JsonText.parse("\" \""), "a space is no control character");
    }

    @Test
    void refusesNestingDeeperThanItsLimit() {
        String deepest = "[".repeat(JsonText.MAX_DEPTH + 1) + "]".repeat(JsonText.MAX_DEPTH + 1);
        Object tree = JsonText.parse(deepest);
        for (int level = 0; level < JsonText.MAX_DEPTH; level++) {
            tree = ((List<?>) tree).get(0);
        }
        assertEquals(List.of(), tree, "the limit itself is read");
        char[] tooDeep = new char[JsonText.MAX_DEPTH + 2];
        Arrays.fill(tooDeep, '[');
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> JsonText.parse(new String(tooDeep)));
        assertTrue(e.getMessage().endsWith("nesting deeper than " + JsonText.MAX_DEPTH), e.getMessage());
        String objects = "{\"a\":".repeat(JsonText.MAX_DEPTH + 1) + "1" + "}".repeat(JsonText.MAX_DEPTH + 1);
        IllegalArgumentException inObjects = assertThrows(IllegalArgumentException.class, () -> JsonText.parse(objects));
        assertTrue(inObjects.getMessage().endsWith("nesting deeper than " + JsonText.MAX_DEPTH), "objects count too");
    }
}
