package lagrange.web;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.File;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import javax.imageio.ImageIO;
import lagrange.files.Json;
import lagrange.files.ReadProblem;
import lagrange.files.StateLink;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.openqa.selenium.By;

/**
 * Files in the page: 'p' downloads the picture, its JSON and its SVG, a link holds a state and opens it
 * (and a damaged one is refused), a file dropped on the page opens, a bad file picked is
 * refused in the desktop's words and changes nothing.
 */
class FilesBrowserTest {

    private static WebPage page;

    @BeforeAll
    static void start() throws IOException {
        page = WebPage.start(1280, 800, 1);
    }

    @AfterAll
    static void stop() throws IOException {
        if (page != null) {
            page.close();
        }
    }

    @BeforeEach
    void open() {
        page.open("");
        page.fitViewport(1280, 720);
    }

    @Test
    void pDownloadsThePictureItsJsonAndItsSvgNumberedOn() throws IOException, ReadProblem {
        page.type("p");
        page.waitUntil("P000.png, P000.json and P000.svg", () -> done("P000.png") && done("P000.json") && done("P000.svg"));
        String svg = Files.readString(page.downloads.resolve("P000.svg"), StandardCharsets.UTF_8);
        assertTrue(svg.startsWith("<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"1280\" height=\"720\""), svg.substring(0, 120));
        assertTrue(svg.contains("function plot"), "the header's texts as text");
        BufferedImage picture = ImageIO.read(page.downloads.resolve("P000.png").toFile());
        assertEquals(1280, picture.getWidth());
        assertEquals(720, picture.getHeight());
        Map<?, ?> json = (Map<?, ?>) Json.parse(Files.readString(page.downloads.resolve("P000.json"), StandardCharsets.UTF_8));
        assertEquals("function plot", json.get("mode"));
        Map<?, ?> view = (Map<?, ?>) json.get("view");
        List<Double> stage = page.numbers("return window.lagrange.stage;");
        assertEquals(stage.get(2), ((Number) view.get("scale")).doubleValue(), 1e-12, "where the stage lies in the picture");
        assertTrue(page.message().contains("downloaded P000.png, P000.json and P000.svg"), page.message());
        page.type("p");
        page.waitUntil("P001.png and P001.json", () -> done("P001.png") && done("P001.json"));
    }

    @Test
    void aLinkOpensTheStateItHoldsAndADamagedOneIsRefused() throws IOException {
        String json = Files.readString(Path.of("data/examples/5-practice-4-cubic-subdivision.json"), StandardCharsets.UTF_8);
        String link = StateLink.encode(json);
        page.open("#" + link);
        assertTrue(page.message().startsWith("opened the link: Practice problem 4"), page.message());
        assertTrue(page.status().startsWith("function plot: method: recursive   n = 4 points"), page.status());
        String damaged = link.substring(0, link.length() - 6);
        page.open("#" + damaged); // the same page, its link changed: refused, and the state shown stays
        page.waitUntil("the refusal", () -> page.message().startsWith("cannot open the link"));
        assertTrue(page.status().startsWith("function plot: method: recursive   n = 4 points"), "nothing changed: " + page.status());
        page.driver.get("about:blank");
        page.open("#" + damaged); // a page opened by a bad link starts as usual, and says why
        // (the browser's zlib, JZlib, finds the cut one as damaged where the JVM's finds it short: both say it may be cut)
        assertTrue(page.message().startsWith("cannot open the link: is ") && page.message().contains("cut short")
                && page.message().endsWith("; nothing changed"), page.message());
        assertTrue(page.status().startsWith("function plot: method: recursive   n = 5 points"), "the sketch as it starts: " + page.status());
    }

    @Test
    void aFileDroppedOnThePageOpens() throws IOException {
        Path file = Path.of("data/examples/3-practice-2-parabola.json").toAbsolutePath();
        int[] at = page.viewport(300, 300);
        for (String type : List.of("dragEnter", "dragOver", "drop")) {
            page.driver.executeCdpCommand("Input.dispatchDragEvent", Map.of("type", type, "x", at[0], "y", at[1],
                    "data", Map.of("items", List.of(), "files", List.of(file.toString()), "dragOperationsMask", 1)));
        }
        page.waitUntil("the dropped file opened", () -> page.message().startsWith("opened 3-practice-2-parabola.json"));
        assertTrue(page.status().startsWith("animation"), page.status());
    }

    @Test
    void aBadFilePickedIsRefusedInTheDesktopsWordsAndNothingChanges() throws IOException {
        Path folder = Files.createTempDirectory("lagrange-bad-");
        Path bad = folder.resolve("bad.json");
        Files.writeString(bad, "{\"format\": 1, \"mode\": \"function plot\", \"constraints\": [{\"t\": 10, \"y\": \"high\"}]}");
        String before = page.status();
        try (JvmSketch desktop = new JvmSketch()) {
            String desktopWords = quietly(() -> desktop.sketch.session().open(bad.toFile()))
                    .replace(folder.getFileName() + "/bad.json", "bad.json");
            page.driver.findElement(By.id("picker")).sendKeys(bad.toString());
            page.waitUntil("the refusal", () -> page.message().startsWith("cannot open bad.json"));
            assertEquals(desktopWords, page.message());
            assertTrue(desktopWords.endsWith("; nothing changed") && desktopWords.contains("constraints[0].y"), desktopWords);
        } finally {
            Files.delete(bad);
            Files.delete(folder);
        }
        assertEquals(before, page.status(), "nothing changed");
    }

    @Test
    void aFingerDragsAPointAndATapAddsOne() throws IOException, ReadProblem {
        page.driver.perform(List.of(Touch.drag(page.driver, page.viewport(100, 300), page.viewport(100, 350), 5)));
        page.waitForNextFrame();
        assertTrue(page.status().contains("selected: 1"), "the finger took point 1: " + page.status());
        page.type(org.openqa.selenium.Keys.TAB);
        for (double x : new double[] {150, 300, 450}) {
            page.driver.perform(List.of(Touch.tap(page.driver, page.viewport(x, 300))));
        }
        page.waitForNextFrame();
        page.script("window.lagrange.link = '';");
        page.type(String.valueOf(TouchKeys.LINK));
        page.waitUntil("the link", () -> !((String) page.script("return window.lagrange.link;")).isEmpty());
        Map<?, ?> curve = (Map<?, ?>) Json.parse(JvmSketch.linked((String) page.script("return window.lagrange.link;")));
        assertEquals(3, ((List<?>) curve.get("points")).size(), "three taps, three points");
        assertTrue(page.buttonRowHeight() > 0, "a finger gets the row of buttons");
        int buttons = ((Number) page.script("return document.querySelectorAll('#keys button').length;")).intValue();
        assertEquals(TouchKeys.of(1, false).size(), buttons, "the curve mode's buttons");
    }

    /** What {@code opening} says, without the line the desktop's opener also prints on the console for a terminal. */
    private static String quietly(java.util.function.Supplier<String> opening) {
        java.io.PrintStream console = System.err;
        java.io.ByteArrayOutputStream printed = new java.io.ByteArrayOutputStream();
        System.setErr(new java.io.PrintStream(printed, true, StandardCharsets.UTF_8));
        try {
            String said = opening.get();
            assertEquals(said + System.lineSeparator(), printed.toString(StandardCharsets.UTF_8), "the console's line is the message");
            return said;
        } finally {
            System.setErr(console);
        }
    }

    /** Whether the download of {@code name} has arrived whole (chromium writes a .crdownload until then). */
    private static boolean done(String name) {
        File file = page.downloads.resolve(name).toFile();
        return file.isFile() && file.length() > 0 && !new File(file.getPath() + ".crdownload").exists();
    }
}
