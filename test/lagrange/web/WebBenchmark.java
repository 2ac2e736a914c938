package lagrange.web;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Locale;
import java.util.stream.Stream;
import lagrange.files.StateLink;
import org.openqa.selenium.interactions.PointerInput;
import org.openqa.selenium.interactions.Sequence;

/**
 * The web build's numbers for BENCHMARKS.md, in headless chromium at 60 frames a second: the
 * time from the start of the page to its first frame, the draw call's time per frame while a
 * point is dragged at 1920 x 1080 in each mode (and in the reference frame, the lecture's Part
 * A, in the same page: hundreds of frames each, median and 90th percentile), and the download.
 * Run by hand, not by the tests: {@code java -cp <the test classpath> lagrange.web.WebBenchmark
 * target/web [another build...]}, each build measured in turn, back to back.
 */
public final class WebBenchmark {

    private static final int WIDTH = 1920;
    private static final int HEIGHT = 1080;
    private static final int MOVES = 300;

    /** A scene: what the page opens (a query or a link), and the point dragged, in stage units. */
    record Scene(String name, String suffix, double x, double y) {
    }

    private WebBenchmark() {
    }

    public static void main(String[] args) throws IOException {
        List<Scene> scenes = new ArrayList<>(List.of(
                new Scene("reference (Part A as the lecture draws it)", "?reference", 200, 200),
                new Scene("function plot, the lecture's 5 points", link("1-part-a-five-points"), 200, 200),
                new Scene("pyramid, practice 4 at t* = 300", link("5-practice-4-cubic-subdivision"), 250, 300)));
        scenes.addAll(BenchmarkScenes.desktops());
        for (String folder : args) {
            try (WebPage page = WebPage.start(WIDTH, HEIGHT + 200, 1)) {
                page.open(Path.of(folder), "");
                page.fitViewport(WIDTH, HEIGHT);
                System.out.printf(Locale.ROOT, "%s: download %,d bytes; first frame %s%n", folder, bytes(Path.of(folder)),
                        firstFrames(page, Path.of(folder)));
                for (Scene scene : scenes) {
                    page.open(Path.of(folder), scene.suffix());
                    System.out.printf(Locale.ROOT, "  %s: %s%n", scene.name(), drag(page, scene));
                }
            }
        }
    }

    private static String link(String example) throws IOException {
        return "#" + StateLink.encode(Files.readString(Path.of("data/examples", example + ".json"), StandardCharsets.UTF_8));
    }

    /** Five loads' first frame, from the start of the navigation: median and range. */
    private static String firstFrames(WebPage page, Path folder) {
        List<Double> starts = new ArrayList<>();
        for (int run = 0; run < 5; run++) {
            page.driver.get("about:blank");
            page.open(folder, "");
            starts.add(((Number) page.script("return window.lagrange.firstFrameMs;")).doubleValue());
        }
        Collections.sort(starts);
        return String.format(Locale.ROOT, "%.0f ms (median of 5, %.0f to %.0f)", starts.get(2), starts.get(0), starts.get(4));
    }

    /** The draw call's times while the scene's point is dragged up and down. */
    private static String drag(WebPage page, Scene scene) {
        int[] from;
        if (scene.suffix().equals("?reference")) { // the reference page lays out its own square
            double scale = Math.min(WIDTH, HEIGHT) / 600.0;
            from = new int[] {(int) ((WIDTH - 600 * scale) / 2 + scale * scene.x()), (int) ((HEIGHT - 600 * scale) / 2 + scale * scene.y())};
        } else {
            from = page.viewport(scene.x(), scene.y());
        }
        page.script("window.lagrange.drawTimes = [];");
        PointerInput mouse = new PointerInput(PointerInput.Kind.MOUSE, "mouse");
        Sequence drag = new Sequence(mouse, 0)
                .addAction(mouse.createPointerMove(Duration.ZERO, PointerInput.Origin.viewport(), from[0], from[1]))
                .addAction(mouse.createPointerDown(PointerInput.MouseButton.LEFT.asArg()));
        for (int i = 0; i < MOVES; i++) { // a frame's time a move: every frame redraws what moved
            drag.addAction(mouse.createPointerMove(Duration.ofMillis(16), PointerInput.Origin.viewport(),
                    from[0], from[1] + (i % 60 < 30 ? i % 30 : 30 - i % 30) * 2));
        }
        page.driver.perform(List.of(drag.addAction(mouse.createPointerUp(PointerInput.MouseButton.LEFT.asArg()))));
        List<Double> times = new ArrayList<>(page.numbers("return window.lagrange.drawTimes;"));
        if (times.isEmpty()) {
            return "no frame drawn: " + page.script("return window.lagrange.problem || 'no problem noted';");
        }
        Collections.sort(times);
        return String.format(Locale.ROOT, "%d frames, median %.2f ms, 90th percentile %.2f ms, most %.2f ms",
                times.size(), times.get(times.size() / 2), times.get(times.size() * 9 / 10), times.get(times.size() - 1));
    }

    private static long bytes(Path folder) throws IOException {
        try (Stream<Path> files = Files.walk(folder)) {
            return files.filter(Files::isRegularFile).mapToLong(f -> f.toFile().length()).sum();
        }
    }
}
