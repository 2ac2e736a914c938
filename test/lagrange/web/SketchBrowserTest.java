package lagrange.web;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.util.List;
import java.util.Map;
import lagrange.Neville;
import lagrange.files.Json;
import lagrange.files.ReadProblem;
import lagrange.view.Key;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.openqa.selenium.Keys;
import org.openqa.selenium.interactions.Actions;

/**
 * The sketch in a real browser, driven by a real mouse and keyboard: it starts as the desktop
 * does, a drag moves a point and the curve with it in the canvas's pixels, a drag that leaves
 * the canvas goes on, and the lesson steps with the desktop's words.
 */
class SketchBrowserTest {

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
        page.waitForNextFrame();
    }

    @Test
    void itStartsAsTheDesktopDoes() throws IOException {
        try (JvmSketch desktop = new JvmSketch()) {
            assertEquals(desktop.spokenStatus(), page.status());
            assertEquals("", page.message());
            assertEquals(desktop.sketch.session().title(), page.driver.getTitle(), "the author's title");
        }
        assertEquals(Boolean.TRUE, page.script("return document.getElementById('unsupported').hidden;"),
                "no word of an unsupported browser where the sketch runs");
        String label = page.driver.findElement(org.openqa.selenium.By.id("stage")).getAttribute("aria-label");
        assertTrue(label.startsWith("function plot: method: recursive") && label.contains("5 constraints: (10, 500), (100, 300)"),
                "the canvas's text alternative: " + label);
    }

    @Test
    void aDragMovesThePointAndTheCurveFollowsInThePixels() throws IOException, ReadProblem {
        int[] from = page.viewport(200, 200);
        int[] to = page.viewport(200, 300);
        new Actions(page.driver).moveToLocation(from[0], from[1]).clickAndHold()
                .moveToLocation(from[0], (from[1] + to[1]) / 2).moveToLocation(to[0], to[1]).release().perform();
        page.waitForNextFrame();
        List<double[]> constraints = constraints();
        assertEquals(200, constraints.get(2)[0], 1, "point 2's t");
        assertEquals(300, constraints.get(2)[1], 1, "point 2's y, dragged 100 down");
        assertTrue(page.status().contains("selected: 2"), page.status());
        double[] ts = constraints.stream().mapToDouble(c -> c[0]).toArray();
        double[] ys = constraints.stream().mapToDouble(c -> c[1]).toArray();
        BufferedImage pixels = page.canvasPixels();
        for (double t : new double[] {150, 300, 450}) {
            int[] at = page.viewport(t, Neville.recursive(ts, ys, t));
            assertTrue(red(pixels, at[0], at[1]), "the recursive (red) curve through the moved point at t = " + t);
        }
    }

    @Test
    void aDragThatLeavesTheCanvasGoesOn() throws IOException, ReadProblem {
        // a finger's first touch shows the row of buttons under the canvas: then there is room off it
        page.driver.perform(List.of(Touch.tap(page.driver, page.viewport(700, 300))));
        page.waitUntil("the row of buttons", () -> page.buttonRowHeight() > 0);
        page.waitForNextFrame();
        int[] from = page.viewport(10, 500);
        double canvasBottom = page.numbers("return [document.getElementById('stage').getBoundingClientRect().bottom];").get(0);
        int below = (int) canvasBottom + (int) (page.buttonRowHeight() / 2);
        // down off the canvas onto the buttons, then along them: only a captured pointer's moves reach the canvas there
        new Actions(page.driver).moveToLocation(from[0], from[1]).clickAndHold()
                .moveToLocation(from[0], below).moveToLocation(from[0] + 100, below).moveToLocation(from[0] + 200, below)
                .release().perform();
        page.waitForNextFrame();
        double[] moved = constraints().get(0);
        double bottom = lagrange.view.Header.freeArea(600, 600, lagrange.view.NumberedDisk.DIAMETER / 2).clampY(1e9);
        assertEquals(bottom, moved[1], 1, "point 0 at the bottom of the drawing area, not where the pointer left the canvas");
        double scale = page.numbers("return window.lagrange.stage;").get(2);
        assertEquals(10 + 200 / scale, moved[0], 2, "point 0 followed the pointer along the buttons, off the canvas");
    }

    @Test
    void theLessonStepsWithTheDesktopsWords() throws IOException {
        try (JvmSketch desktop = new JvmSketch()) {
            page.type("l");
            desktop.type("l");
            assertEquals(desktop.spokenStatus(), page.status(), "page 1");
            page.type("n");
            desktop.type("n");
            assertEquals(desktop.spokenStatus(), page.status(), "page 2");
            page.type(Keys.PAGE_DOWN);
            desktop.key(Key.coded(Key.PAGE_DOWN));
            assertEquals(desktop.spokenStatus(), page.status(), "page 3, by PAGE DOWN");
            page.type("b");
            desktop.type("b");
            assertEquals(desktop.spokenStatus(), page.status(), "page 2 again");
            assertEquals(desktop.sketch.session().messages(0).replace('\n', ' '), page.message());
            page.type("l");
        }
    }

    @Test
    void theCurveModeAddsAPointAtEachClick() throws IOException, ReadProblem {
        page.type(Keys.TAB);
        assertTrue(page.status().startsWith("curve by subdivision"), page.status());
        for (double[] at : new double[][] {{150, 400}, {300, 200}, {450, 400}}) {
            int[] click = page.viewport(at[0], at[1]);
            new Actions(page.driver).moveToLocation(click[0], click[1]).click().perform();
        }
        page.waitForNextFrame();
        List<?> points = (List<?>) snapshot().get("points");
        assertEquals(3, points.size(), "three clicks, three points");
        BufferedImage pixels = page.canvasPixels();
        int[] middle = page.viewport(300, 200);
        assertTrue(notWhite(pixels, middle[0], middle[1]), "the curve passes through the middle point");
    }

    /** The page's snapshot of what it shows, through its link. */
    private static Map<?, ?> snapshot() throws ReadProblem {
        page.script("window.lagrange.link = '';");
        page.type(String.valueOf(TouchKeys.LINK));
        page.waitUntil("the link", () -> !((String) page.script("return window.lagrange.link;")).isEmpty());
        return (Map<?, ?>) Json.parse(JvmSketch.linked((String) page.script("return window.lagrange.link;")));
    }

    private static List<double[]> constraints() throws ReadProblem {
        return ((List<?>) snapshot().get("constraints")).stream().map(c -> (Map<?, ?>) c)
                .map(c -> new double[] {((Number) c.get("t")).doubleValue(), ((Number) c.get("y")).doubleValue()}).toList();
    }

    static boolean red(BufferedImage pixels, int x, int y) {
        return around(pixels, x, y, rgb -> (rgb >> 16 & 0xFF) > 180 && (rgb >> 8 & 0xFF) < 120 && (rgb & 0xFF) < 120);
    }

    private static boolean notWhite(BufferedImage pixels, int x, int y) {
        return around(pixels, x, y, rgb -> (rgb & 0xFFFFFF) != 0xFFFFFF);
    }

    /** Whether a pixel within two of (x, y) is so: a curve's 2-unit stroke, antialiased, lies within. */
    private static boolean around(BufferedImage pixels, int x, int y, java.util.function.IntPredicate is) {
        for (int dx = -2; dx <= 2; dx++) {
            for (int dy = -2; dy <= 2; dy++) {
                if (is.test(pixels.getRGB(x + dx, y + dy))) {
                    return true;
                }
            }
        }
        return false;
    }
}
