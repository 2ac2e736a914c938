package lagrange.sketch;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;

/** In the real window: 'w' writes pictures/index.html with the snapshots so far, and 'W' again. */
class ProjectPageWindowTest {

    @Test
    void wWritesThePageWithTheSnapshotsSoFar() throws Exception {
        try (RealWindow window = new RealWindow()) {
            window.key("p");
            window.awaitPicture("P000.json");
            window.key("w");
            String page = read(window.awaitPicture("index.html"));
            assertTrue(page.contains("<p class=\"name\">Window Test</p>"), page);
            assertTrue(page.contains("<img class=\"screen\" src=\"P000.jpg\" alt=\"Snapshot P000: function plot, 5 points, recursive\""), page);
            assertTrue(window.listPictures().contains("face.jpg"), window.listPictures().toString());
            assertTrue(window.listPictures().contains("P000.svg"), "p writes the vector picture beside the JPEG: " + window.listPictures());

            window.key("Tab");
            window.key("p");
            window.awaitPicture("P001.json");
            window.key("shift+w");
            long end = System.currentTimeMillis() + 10_000;
            while (!read(window.pictures.resolve("index.html")).contains("P001.jpg") && System.currentTimeMillis() < end) {
                Thread.sleep(100);
            }
            page = read(window.pictures.resolve("index.html"));
            assertTrue(page.indexOf("<img class=\"screen\" src=\"P001.jpg\" alt=\"Snapshot P001: curve by subdivision, 0 points")
                    > page.indexOf("<section id=\"part-b\">"), "W wrote it again, the curve in Part B: " + page);
            assertTrue(page.indexOf("<section id=\"part-b\">") > page.indexOf("<img class=\"screen\" src=\"P000.jpg\""),
                    "the plot in Part A, before it: " + page);
            // the window's data/ holds the shipped silhouette: the console hears so at each writing
            assertTrue(window.log().contains("wrote pictures/index.html with 2 snapshots: open it in a browser; but"
                    + " data/pic.jpg is still the shipped silhouette"), window.log());
        }
    }

    private static String read(Path file) throws java.io.IOException {
        return Files.readString(file, StandardCharsets.UTF_8);
    }
}
