package lagrange.web;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Locale;
import java.util.stream.Stream;
import org.openqa.selenium.interactions.Actions;

/**
 * The web build's numbers for BENCHMARKS.md, in headless chromium (60 frames a second):
 * the time from the start of the page to its first frame, the draw call's time per frame while a
 * point is dragged at 1920 x 1080 (hundreds of frames, median and 90th percentile), and the
 * download. Run by hand, not by the tests: {@code mvn -q test-compile exec:exec
 * -Dexec.executable=java -Dexec.classpathScope=test -Dexec.args="-cp %classpath lagrange.web.WebBenchmark
 * target/web"} (any number of built folders, each measured in turn, back to back).
 */
public final class WebBenchmark {

    private static final int WIDTH = 1920;
    private static final int HEIGHT = 1080;
    private static final int MOVES = 400;

    private WebBenchmark() {
    }

    public static void main(String[] args) throws IOException {
        for (String folder : args) {
            try (WebPage page = WebPage.start(WIDTH, HEIGHT, 1)) {
                page.open(Path.of(folder), "?reference");
                page.fitViewport(WIDTH, HEIGHT);
                measure(page, Path.of(folder));
            }
        }
    }

    private static void measure(WebPage page, Path folder) throws IOException {
        List<Double> starts = new ArrayList<>();
        for (int run = 0; run < 5; run++) {
            page.open(folder, "?reference");
            starts.add(((Number) page.script("return window.lagrange.firstFrameMs;")).doubleValue());
        }
        List<Double> viewport = page.numbers("return [document.documentElement.clientWidth, document.documentElement.clientHeight];");
        double scale = Math.min(viewport.get(0), viewport.get(1)) / 600;
        double left = (viewport.get(0) - 600 * scale) / 2;
        double top = (viewport.get(1) - 600 * scale) / 2;
        page.script("window.lagrange.drawTimes = [];");
        Actions drag = new Actions(page.driver, Duration.ofMillis(16))
                .moveToLocation((int) (left + scale * 200), (int) (top + scale * 200)).clickAndHold();
        for (int i = 0; i < MOVES; i++) {
            drag.moveToLocation((int) (left + scale * 200), (int) (top + scale * (200 + (i % 100))));
        }
        drag.release().perform();
        List<Double> times = new ArrayList<>(page.numbers("return window.lagrange.drawTimes;"));
        Collections.sort(times);
        long bytes;
        try (Stream<Path> files = Files.walk(folder)) {
            bytes = files.filter(Files::isRegularFile).mapToLong(f -> f.toFile().length()).sum();
        }
        Collections.sort(starts);
        System.out.printf(Locale.ROOT, "%s: viewport %.0f x %.0f; %d frames while dragging: median %.2f ms, 90th %.2f ms;"
                        + " first frame %.0f ms (median of 5, %.0f..%.0f); download %,d bytes%n",
                folder, viewport.get(0), viewport.get(1), times.size(), times.get(times.size() / 2),
                times.get(times.size() * 9 / 10), starts.get(2), starts.get(0), starts.get(4), bytes);
    }
}
