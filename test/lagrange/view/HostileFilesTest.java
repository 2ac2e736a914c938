package lagrange.view;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.File;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import lagrange.files.Json;
import lagrange.files.ReadProblem;
import lagrange.sketch.Console;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/**
 * Files made to hurt: each is refused by name at once, with the bound it broke, on the console
 * too, and nothing changes; what the parser throws, Errors included, never leaves the reader.
 */
class HostileFilesTest {

    @TempDir
    Path folder;

    private final OpenerTest modes = new OpenerTest();

    private List<String> snapshots() {
        return modes.views.stream().map(v -> v.snapshot().toString()).toList();
    }

    private Opener opener() {
        return new Opener(folder.resolve("data/examples").toFile(), folder.resolve("pictures").toFile(), modes.views);
    }

    private static byte[] hostile(String kind) {
        return switch (kind) {
            case "deep" -> "[".repeat(100_000).getBytes(StandardCharsets.UTF_8);
            case "deep-in-a-field" -> ("{\"mode\": \"curve by subdivision\", \"points\": " + "[{\"x\": ".repeat(30))
                    .getBytes(StandardCharsets.UTF_8);
            case "megabytes" -> ("{\"title\": \"" + "x".repeat(5_000_000) + "\"}").getBytes(StandardCharsets.UTF_8);
            case "long-text" -> ("{\"title\": \"" + "x".repeat(20_000) + "\"}").getBytes(StandardCharsets.UTF_8);
            case "huge-array" -> ("{\"mode\": \"curve by subdivision\", \"levels\": 8, \"points\": ["
                    + "{\"x\": 100, \"y\": 200},".repeat(20_000) + "{\"x\": 1, \"y\": 2}]}").getBytes(StandardCharsets.UTF_8);
            case "long-number" -> ("{\"format\": 1" + "0".repeat(500_000) + "}").getBytes(StandardCharsets.UTF_8);
            case "utf-16" -> ("\uFEFF{\"mode\": \"animation\"}").getBytes(StandardCharsets.UTF_16LE);
            case "utf-16-unmarked" -> "{\"mode\": \"animation\"}".getBytes(StandardCharsets.UTF_16LE);
            case "png" -> new byte[] {(byte) 0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n', 0, 0, 0, 13};
            case "latin-1" -> "{\"title\": \"Zo\u00EB\"}".getBytes(StandardCharsets.ISO_8859_1);
            default -> throw new IllegalArgumentException(kind);
        };
    }

    @ParameterizedTest(name = "{0}")
    @CsvSource(delimiter = '|', textBlock = """
        deep            | nests deeper than 20 levels of [ ] and { }, the most a file may (at character 20)
        deep-in-a-field | nests deeper than 20 levels
        megabytes       | is larger than 1,000,000 bytes, the most a file may hold (5000013 bytes)
        long-text       | has a text longer than 10,000 characters, the most a file may hold (the text at character 10)
        huge-array      | has an array or object of more than 1,000 items, the most a file may hold
        long-number     | has a number or word longer than 100 characters
        utf-16          | is UTF-16 text: save it as UTF-8
        utf-16-unmarked | is not text: it holds the control character U+0000 (character 1)
        png             | is not UTF-8 text: byte 0x89 at offset 0 is no UTF-8 character
        latin-1         | is not UTF-8 text: byte 0xEB at offset 13 is no UTF-8 character
        """)
    void eachIsRefusedAtOnceByTheBoundItBrokeAndChangesNothing(String kind, String reason) throws IOException {
        Path file = Files.write(folder.resolve(kind + ".json"), hostile(kind));
        List<String> before = snapshots();
        long start = System.nanoTime();
        Console.Said<Opener.Opened> said = Console.capture(() -> opener().open(file.toFile()));
        double seconds = (System.nanoTime() - start) / 1e9;
        String message = said.value().message();
        assertEquals(-1, said.value().view());
        assertTrue(message.startsWith("cannot open " + folder.getFileName() + "/" + kind + ".json: " + reason), message);
        assertTrue(message.endsWith("; nothing changed"), message);
        assertTrue(message.length() < Opener.MAX_MESSAGE + 20, "short enough to lay out every frame: " + message.length());
        assertEquals(message + System.lineSeparator(), said.printed(), "one line on the console");
        assertEquals(before, snapshots());
        // a shared machine can be slow: the bound is a second, far above the milliseconds it takes
        assertTrue(seconds < 1, "answered at once: " + seconds + " s");
    }

    @Test
    void anyJsonValueIsATreeAndItsReaderSaysWhatItIsNot() throws IOException, ReadProblem {
        File file = Files.writeString(folder.resolve("f.json"), "{}").toFile();
        assertEquals(java.util.Map.of(), Json.read(file));
        assertEquals(java.util.List.of(1.0), Json.read(Files.writeString(folder.resolve("g.json"), "[1]").toFile()));
        assertEquals("is not valid JSON at character 7: '}' expected", assertThrows(ReadProblem.class,
                () -> Json.read(Files.writeString(folder.resolve("h.json"), "{\"a\":1").toFile())).getMessage());
    }

    @Test
    void aLongTitleIsShortenedOnceIntoTheMessage() throws IOException {
        Path file = Files.writeString(folder.resolve("titled.json"), "{\"format\": 1, \"mode\": \"curve by subdivision\","
                + " \"points\": [], \"levels\": 3, \"title\": \"" + "long\\n title ".repeat(500) + "\"}");
        String message = Console.capture(() -> opener().open(file.toFile())).value().message();
        assertEquals(Opener.MAX_MESSAGE, message.length(), message);
        assertTrue(message.startsWith("opened " + folder.getFileName() + "/titled.json: long title long title"), message);
        assertTrue(message.endsWith(TextFit.ELLIPSIS), message);
        assertEquals("a b c", Opener.shortened("a\n b\t\tc"));
        assertEquals("x".repeat(Opener.MAX_MESSAGE), Opener.shortened("x".repeat(Opener.MAX_MESSAGE)));
    }

    @Test
    void theExamplesAreTheUsersOwnAndTheBuiltInOnesFileByFile() throws IOException {
        Path examples = Files.createDirectories(folder.resolve("data/examples"));
        Files.copy(OpenerTest.EXAMPLES.resolve("7-curve-uniform-loop.json"), examples.resolve("0-mine.json"));
        Opener opener = opener();
        String first = opener.next().message();
        assertTrue(first.startsWith("opened examples/0-mine.json: "), first);
        assertTrue(opener.next().message().startsWith("opened examples/1-part-a-five-points.json"),
                "a user's own example hides not the built-in ones");
    }
}
