package lagrange.web;

import static org.junit.jupiter.api.Assertions.fail;

import java.awt.image.BufferedImage;
import java.io.ByteArrayInputStream;
import java.io.File;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.Base64;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.function.BooleanSupplier;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Assumptions;
import org.openqa.selenium.JavascriptExecutor;
import org.openqa.selenium.chrome.ChromeDriver;
import org.openqa.selenium.chrome.ChromeDriverService;
import org.openqa.selenium.chrome.ChromeOptions;

/**
 * The web build (target/web/, made by {@code mvn -q -Pweb package -DskipTests}) opened from
 * file:// in Debian's chromium, headless, driven through its own chromedriver: nothing is
 * downloaded, neither a driver nor a browser. A test class starts one and shares it, since a
 * start takes seconds. Without chromium or the build the test is skipped, except in CI
 * (CI=true), where the browser tests must run.
 */
final class WebPage implements AutoCloseable {

    static final Path BUILD = Path.of("target", "web");
    private static final File CHROMIUM = new File("/usr/bin/chromium");
    private static final File DRIVER = new File("/usr/bin/chromedriver");
    private static final Duration PATIENCE = Duration.ofSeconds(20);

    final ChromeDriver driver;
    final Path downloads;

    private WebPage(ChromeDriver driver, Path downloads) {
        this.driver = driver;
        this.downloads = downloads;
    }

    /** A browser of a window of width x height CSS pixels at {@code ratio} device pixels each, on a blank page. */
    static WebPage start(int width, int height, double ratio) throws IOException {
        return start(width, height, ratio, List.of());
    }

    /** The same, with more of chromium's flags (a benchmark's that uncap the frame rate). */
    static WebPage start(int width, int height, double ratio, List<String> flags) throws IOException {
        require();
        Path downloads = Files.createTempDirectory("lagrange-downloads-");
        ChromeOptions options = new ChromeOptions();
        options.setBinary(CHROMIUM);
        options.addArguments("--headless=new", "--no-sandbox", "--disable-dev-shm-usage", "--disable-gpu",
                "--window-size=" + width + "," + height, "--force-device-scale-factor=" + ratio,
                "--hide-scrollbars", "--disable-background-networking", "--disable-component-update",
                "--no-first-run", "--disable-sync");
        options.addArguments(flags);
        Map<String, Object> prefs = new HashMap<>();
        prefs.put("download.default_directory", downloads.toAbsolutePath().toString());
        prefs.put("download.prompt_for_download", false);
        prefs.put("profile.default_content_setting_values.automatic_downloads", 1);
        options.setExperimentalOption("prefs", prefs);
        ChromeDriverService service = new ChromeDriverService.Builder().usingDriverExecutable(DRIVER).build();
        return new WebPage(new ChromeDriver(service, options), downloads);
    }

    /** Skips the test where there is no browser or no build, except in CI, where it fails. */
    static void require() {
        String missing = !CHROMIUM.canExecute() ? "no chromium at " + CHROMIUM
                : !DRIVER.canExecute() ? "no chromedriver at " + DRIVER + " (Debian's chromium-driver)"
                : !Files.isRegularFile(BUILD.resolve("index.html")) ? "no web build: mvn -q -Pweb package -DskipTests" : null;
        if (missing != null && "true".equals(System.getenv("CI"))) {
            fail("CI must run the browser tests: " + missing + " (see .ci/run)");
        }
        Assumptions.assumeTrue(missing == null, missing + ": the browser test is skipped");
    }

    /** Opens the build's page from file://, with {@code suffix} after index.html (a query or a #link), and waits for its first frame. */
    void open(String suffix) {
        open(BUILD, suffix);
    }

    /** Opens the index.html of {@code folder}, a web build, as {@link #open(String)} does. */
    void open(Path folder, String suffix) {
        driver.get(folder.toAbsolutePath().resolve("index.html").toUri() + suffix);
        waitUntil("the page's first frame", () -> frames() >= 1);
    }

    /** Resizes the window so that the page's viewport is width x height CSS pixels (the window's frame takes some). */
    void fitViewport(int width, int height) {
        List<Double> inner = numbers("return [document.documentElement.clientWidth, document.documentElement.clientHeight];");
        org.openqa.selenium.Dimension window = driver.manage().window().getSize();
        driver.manage().window().setSize(new org.openqa.selenium.Dimension(
                window.width + width - inner.get(0).intValue(), window.height + height - inner.get(1).intValue()));
        waitUntil("a viewport of " + width + " x " + height, () -> numbers(
                "return [document.documentElement.clientWidth, document.documentElement.clientHeight];")
                .equals(List.of((double) width, (double) height)));
    }

    /** The live region's status line, as a screen reader hears it. */
    String status() {
        return (String) script("return document.getElementById('status').textContent;");
    }

    /** The live region's messages. */
    String message() {
        return (String) script("return document.getElementById('message').textContent;");
    }

    /** Types {@code keys} as a keyboard does (Selenium's Keys for TAB, ENTER, the arrows), then waits for a frame. */
    void type(CharSequence... keys) {
        new org.openqa.selenium.interactions.Actions(driver).sendKeys(keys).perform();
        waitForNextFrame();
    }

    /** Where stage unit (x, y) lies in the viewport's CSS pixels, as the page laid the stage out last. */
    int[] viewport(double x, double y) {
        List<Double> stage = numbers("return window.lagrange.stage;");
        return new int[] {(int) Math.round(stage.get(0) + stage.get(2) * x), (int) Math.round(stage.get(1) + stage.get(2) * y)};
    }

    /** The height of the row of buttons for a finger, 0 while it is hidden. */
    double buttonRowHeight() {
        return numbers("return [document.getElementById('keys').getBoundingClientRect().height];").get(0);
    }

    /** The frames the page has drawn so far (its note for tests, window.lagrange.frames). */
    long frames() {
        Object frames = script("return window.lagrange && window.lagrange.frames || 0;");
        return ((Number) frames).longValue();
    }

    Object script(String javascript, Object... arguments) {
        return ((JavascriptExecutor) driver).executeScript(javascript, arguments);
    }

    /** Waits for {@code condition}, failing with {@code what} once the patience is over. */
    void waitUntil(String what, BooleanSupplier condition) {
        long end = System.nanoTime() + PATIENCE.toNanos();
        while (!condition.getAsBoolean()) {
            if (System.nanoTime() > end) {
                fail("waited " + PATIENCE.toSeconds() + " s for " + what + "; the page's problem: "
                        + script("return window.lagrange && window.lagrange.problem || 'none';"));
            }
            try {
                Thread.sleep(20);
            } catch (InterruptedException interrupted) {
                Thread.currentThread().interrupt();
                fail("interrupted while waiting for " + what);
            }
        }
    }

    /** Waits until the page has drawn a frame after this call: what an input changed is then on the canvas. */
    void waitForNextFrame() {
        long seen = frames();
        waitUntil("a frame after the input", () -> frames() > seen);
    }

    /** The canvas's pixels, in device pixels, as the page drew them. */
    BufferedImage canvasPixels() throws IOException {
        String url = (String) script("return document.getElementById('stage').toDataURL('image/png');");
        byte[] png = Base64.getDecoder().decode(url.substring(url.indexOf(',') + 1));
        return ImageIO.read(new ByteArrayInputStream(png));
    }

    /** The numbers a script returns as a list, as doubles. */
    @SuppressWarnings("unchecked")
    List<Double> numbers(String javascript, Object... arguments) {
        return ((List<Object>) script(javascript, arguments)).stream().map(n -> ((Number) n).doubleValue()).toList();
    }

    @Override
    public void close() throws IOException {
        driver.quit();
        try (var files = Files.walk(downloads)) {
            for (Path p : files.sorted(java.util.Comparator.reverseOrder()).toList()) {
                Files.deleteIfExists(p);
            }
        }
    }
}
