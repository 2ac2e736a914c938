package lagrange.sketch;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import processing.data.JSONArray;
import processing.data.JSONObject;

/** The real window opens a file given as its argument, and with 'o' the snapshot it just made. */
class OpenWindowTest {

    private static final Path EXAMPLE = Path.of("data", "examples", "4-practice-3-cubic-smoothing.json")
            .toAbsolutePath();

    @Test
    void anExampleOpensByArgumentAndItsSnapshotByOSnapsAgainToTheSameJsonAndPicture() throws Exception {
        try (RealWindow window = new RealWindow(EXAMPLE.toString())) {
            window.key("x"); // a key no mode uses ends the "opened ..." notice, so both snaps show the same
            window.key("p");
            JSONObject first = RealWindow.json(window.awaitPicture("P000.json"));
            BufferedImage firstPicture = RealWindow.image(window.awaitPicture("P000.jpg"));
            JSONObject example = RealWindow.json(EXAMPLE);
            assertEquals("function plot", first.getString("mode"));
            JSONArray constraints = first.getJSONArray("constraints");
            JSONArray expected = example.getJSONArray("constraints");
            assertEquals(expected.size(), constraints.size());
            for (int i = 0; i < expected.size(); i++) {
                assertEquals(expected.getJSONObject(i).getDouble("t"), constraints.getJSONObject(i).getDouble("t"));
                assertEquals(expected.getJSONObject(i).getDouble("y"), constraints.getJSONObject(i).getDouble("y"));
            }

            window.key("Tab"); // elsewhere first: 'o' must bring the plot back
            // data/ here holds no examples/: 'o' opens the built-in ones (file by file), then the snapshot
            long examples;
            try (var listing = java.nio.file.Files.list(Path.of("data", "examples"))) {
                examples = listing.filter(f -> f.toString().endsWith(".json")).count();
            }
            for (int i = 0; i < examples + 1; i++) {
                window.key("o");
            }
            window.key("x");
            window.key("p");
            JSONObject second = RealWindow.json(window.awaitPicture("P001.json"));
            BufferedImage secondPicture = RealWindow.image(window.awaitPicture("P001.jpg"));
            assertEquals(first.toString(), second.toString());
            int[] a = firstPicture.getRGB(0, 0, firstPicture.getWidth(), firstPicture.getHeight(), null, 0,
                    firstPicture.getWidth());
            int[] b = secondPicture.getRGB(0, 0, secondPicture.getWidth(), secondPicture.getHeight(), null, 0,
                    secondPicture.getWidth());
            assertArrayEquals(a, b, "the same frame, pixel for pixel");
        }
    }

    @Test
    void aMissingFileLeavesTheSketchStartedAndUsable() throws Exception {
        try (RealWindow window = new RealWindow("no-such-file.json")) {
            window.key("x");
            window.key("p");
            JSONObject data = RealWindow.json(window.awaitPicture("P000.json"));
            assertEquals("function plot", data.getString("mode"));
            assertEquals(5, data.getJSONArray("constraints").size(), "the lecture's five points, as always");
            String log = Files.readString(window.folder.resolve("sketch.log"));
            assertTrue(!log.contains("Exception"), log);
            assertTrue(log.contains("cannot open no-such-file.json: does not exist; nothing changed"),
                    "the refusal on the console: " + log);
        }
    }

    @Test
    void aHostileFileIsRefusedAtOnceAndTheWindowAnswersTheNextKey() throws Exception {
        // a hundred thousand nested arrays: a recursive parser's stack would not hold them
        Path deep = Files.createTempFile("lagrange-deep-", ".json");
        Files.writeString(deep, "[".repeat(100_000));
        try (RealWindow window = new RealWindow(deep.toString())) {
            window.key("x");
            window.key("p");
            JSONObject data = RealWindow.json(window.awaitPicture("P000.json"));
            assertEquals("function plot", data.getString("mode"), "the window draws and snaps on");
            String log = Files.readString(window.folder.resolve("sketch.log"));
            assertTrue(log.contains("cannot open " + deep.getParent().getFileName() + "/" + deep.getFileName()
                    + ": nests deeper than 20 levels"), log);
            assertTrue(!log.contains("Error") && !log.contains("Exception"), log);
        } finally {
            Files.delete(deep);
        }
    }
}
