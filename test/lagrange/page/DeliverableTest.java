package lagrange.page;

import static lagrange.page.PageFolder.plot;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Color;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/**
 * The page in the lecture's deliverables (issue 27, item 12): a section for Part A, one for Part
 * B, then the animation and the samples, each with its snapshots newest first; and which source
 * files are each part's own, for the listing.
 */
class DeliverableTest {

    private static final Color[] RED = {Color.RED, Color.RED, Color.RED, Color.RED};

    @Test
    void eachPartHasItsSectionInTheLecturesOrderWithItsSnapshotsNewestFirst() throws IOException {
        try (PageFolder folder = PageFolder.withAuthor()) {
            folder.snapshot("P000", "{\"mode\": \"animation\", \"keyframes\": [{}, {}]}", RED);
            folder.snapshot("P001", plot(5, "recursive"), RED);
            folder.snapshot("P002", "{\"mode\": \"curve by subdivision\", \"points\": [{}, {}], \"levels\": 3}", RED);
            folder.snapshot("P003", "{\"mode\": \"function samples\", \"function\": \"runge\", \"n\": 11}", RED);
            folder.snapshot("P004", plot(3, "iterative"), RED);
            folder.snapshot("P005", "{\"mode\": \"curve by", RED);
            folder.snapshot("P006", "{\"mode\": \"a mode of the future\"}", RED);
            assertTrue(folder.write().written());
            String html = folder.html();
            List<Integer> sections = new ArrayList<>();
            for (String id : List.of("part-a", "part-b", "animation", "samples", "other")) {
                sections.add(html.indexOf("<section id=\"" + id + "\">"));
            }
            for (int k = 0; k < sections.size(); k++) {
                assertTrue(sections.get(k) > (k == 0 ? 0 : sections.get(k - 1)), "section " + k + " in order: " + html);
            }
            assertTrue(html.contains("<section id=\"part-a\">\n<h3>Part A: Neville&#39;s algorithm on the function plot,"
                    + " and its pyramid</h3>\n<figure id=\"P004\">"), "Part A, its newest first: " + html);
            assertTrue(in(html, "P004", sections, 0) && in(html, "P001", sections, 0)
                    && html.indexOf("id=\"P004\"") < html.indexOf("id=\"P001\""), html);
            assertTrue(in(html, "P002", sections, 1), "the curve in Part B");
            assertTrue(in(html, "P000", sections, 2), "the animation in its own");
            assertTrue(in(html, "P003", sections, 3), "the samples in theirs");
            assertTrue(in(html, "P005", sections, 4) && in(html, "P006", sections, 4),
                    "a broken JSON and an unknown mode under the other snapshots");
        }
    }

    /** Whether the figure {@code name} lies in section {@code k} (before the next one starts). */
    private static boolean in(String html, String name, List<Integer> sections, int k) {
        int at = html.indexOf("<figure id=\"" + name + "\">");
        int end = k + 1 < sections.size() ? sections.get(k + 1) : html.indexOf("<section id=\"program\">");
        return at > sections.get(k) && at < end;
    }

    @Test
    void aPartWithNoSnapshotSaysHowToSnapOneAndNoOtherSectionIsMade() throws IOException {
        try (PageFolder folder = PageFolder.withAuthor()) {
            folder.snapshot("P000", plot(5, "recursive"), RED);
            folder.write();
            String html = folder.html();
            assertTrue(html.contains("<p>No snapshot of the curve by subdivision yet: TAB to it in the sketch's window,"
                    + " press p, then w to write this page again.</p>"), html);
            assertTrue(html.contains("No snapshot of the animation yet"), html);
            assertTrue(html.contains("No snapshot of the function samples yet"), html);
            assertFalse(html.contains("No snapshot of the function plot"), html);
            assertFalse(html.contains("<section id=\"other\">"), "no empty section of others: " + html);
        }
    }

    @ParameterizedTest
    @CsvSource({
        "lagrange/Neville.java, NEVILLE",
        "lagrange/ScaledTableau.java, NEVILLE",
        "lagrange/plot/Pyramid.java, PART_A",
        "lagrange/sketch/plot/PyramidPanel.java, PART_A",
        "lagrange/view/plot/PyramidPanel.java, PART_A",
        "lagrange/Subdivision.java, PART_B",
        "lagrange/CatmullRom.java, PART_B",
        "lagrange/curve/Polyline.java, PART_B",
        "lagrange/animation/Playback.java, ANIMATION",
        "lagrange/Nodes.java, SAMPLES",
        "lagrange/samples/NodeSet.java, SAMPLES",
        "lagrange/page/ProjectPage.java, ",
        "lagrange/sketch/Sketch.java, ",
        "lagrange/plotter/Plotter.java, ",
        "lagrange/plot/notes.txt, ",
        "lagrange/Nodes.txt, ",
        "other/Neville.java, ",
        "lagrange/mode/Nodes.java, "
    })
    void aSourceFileIsThePartsWhoseClassOrFolderItIs(String path, String owner) {
        for (Deliverable part : Deliverable.values()) {
            assertEquals(part.name().equals(owner), part.owns(path), path + " and " + part);
        }
    }

    @Test
    void everyFileOfTheProgramIsOnePartsAtMostAndEachPartHasFiles() throws IOException {
        Path src = Path.of("src");
        List<String> paths;
        try (Stream<Path> walk = Files.walk(src)) {
            paths = walk.filter(Files::isRegularFile).map(p -> src.relativize(p).toString().replace('\\', '/')).toList();
        }
        for (String path : paths) {
            long owners = Stream.of(Deliverable.values()).filter(part -> part.owns(path)).count();
            assertTrue(owners <= 1, path + " is listed once at most");
        }
        for (Deliverable part : Deliverable.values()) {
            long own = paths.stream().filter(part::owns).count();
            assertEquals(part != Deliverable.OTHER, own > 0, part + " owns " + own + " files");
        }
    }
}
