package lagrange.sketch;

import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.awt.image.BufferedImage;
import java.io.File;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;
import javax.imageio.ImageIO;
import lagrange.curve.SubdivisionCurve;
import lagrange.view.Header;
import lagrange.view.Offscreen;
import lagrange.view.curve.SubdivisionCurveView;
import lagrange.window.Layout;
import org.junit.jupiter.api.Assumptions;
import processing.data.JSONObject;

/**
 * The real sketch in its own JVM and window, driven by real X events from xdotool, in a folder of
 * its own (a copy of data/ and an empty pictures/), so no user's picture is touched. The window
 * bears a title made for this run, so the events reach no other window.
 */
final class RealWindow implements AutoCloseable {

    private static final long TIMEOUT_MS = 30_000;

    final Path folder;
    final Path pictures;
    private final String title;
    private final Process sketch;
    private final String window;

    /** Skips the test without a display, except in CI, where the real window must run. */
    static void requireDisplay() {
        boolean ready = System.getenv("DISPLAY") != null && onPath("xdotool");
        if (!ready && "true".equals(System.getenv("CI"))) {
            fail("CI must run the real-window tests: DISPLAY and xdotool are needed (see .ci/run)");
        }
        Assumptions.assumeTrue(ready, "no DISPLAY or no xdotool: the real-window test is skipped");
    }

    /** The sketch started with these arguments after its class name (a file to open). */
    RealWindow(String... sketchArguments) throws IOException, InterruptedException {
        requireDisplay();
        folder = Files.createTempDirectory("lagrange-window-");
        pictures = Files.createDirectories(folder.resolve("pictures"));
        Path data = Files.createDirectories(folder.resolve("data"));
        Files.copy(Path.of("data", Header.PICTURE_FILE), data.resolve(Header.PICTURE_FILE),
                StandardCopyOption.REPLACE_EXISTING);
        title = "window test " + ProcessHandle.current().pid() + "-" + System.nanoTime();
        Files.writeString(data.resolve(Header.AUTHOR_FILE),
                new JSONObject().setString("title", title).setString("name", "Window Test").toString(),
                StandardCharsets.UTF_8);
        String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        List<String> command = new ArrayList<>(List.of(java, "-cp", System.getProperty("java.class.path"),
                Sketch.class.getName()));
        command.addAll(List.of(sketchArguments));
        sketch = new ProcessBuilder(command)
                .directory(folder.toFile())
                .redirectErrorStream(true)
                .redirectOutput(folder.resolve("sketch.log").toFile())
                .start();
        window = awaitWindow();
        // the first frames are drawn just after the window shows
        Thread.sleep(1500);
    }

    private String awaitWindow() throws IOException, InterruptedException {
        long end = System.currentTimeMillis() + TIMEOUT_MS;
        while (System.currentTimeMillis() < end) {
            if (!sketch.isAlive()) {
                fail("the sketch ended: " + Files.readString(folder.resolve("sketch.log")));
            }
            String found = run("xdotool", "search", "--onlyvisible", "--name", title).trim();
            if (!found.isEmpty()) {
                return found.lines().findFirst().orElseThrow();
            }
            Thread.sleep(200);
        }
        throw new AssertionError("no window titled '" + title + "' within " + TIMEOUT_MS + " ms");
    }

    /** A press and release at (x, y) in the window's pixels. */
    void click(int x, int y) throws IOException, InterruptedException {
        moveTo(x, y);
        xdotool("mousedown", "1");
        pause();
        xdotool("mouseup", "1");
        pause();
    }

    /**
     * A press and release at stage point (x, y) of a window laid out as {@code layout}: at the
     * window pixel nearest to it, so that the sketch gets it to within half a pixel.
     */
    void clickOnStage(Layout layout, double x, double y) throws IOException, InterruptedException {
        click((int) Math.round(layout.stageX() + layout.scale() * x), (int) Math.round(layout.stageY() + layout.scale() * y));
    }

    /** Where the curve mode's stage lies in a window of this size: its band keeps one height (issue 27, item 3). */
    static Layout curveLayout(int width, int height) {
        return Offscreen.layout(new SubdivisionCurveView(new SubdivisionCurve(Layout.STAGE, Layout.STAGE), Offscreen.FONTS),
                width, height);
    }

    /** Press at (x0, y0), move in steps to (x1, y1), release. */
    void drag(int x0, int y0, int x1, int y1) throws IOException, InterruptedException {
        moveTo(x0, y0);
        xdotool("mousedown", "1");
        pause();
        int steps = 10;
        for (int k = 1; k <= steps; k++) {
            moveTo(x0 + (x1 - x0) * k / steps, y0 + (y1 - y0) * k / steps);
        }
        xdotool("mouseup", "1");
        pause();
    }

    /**
     * Types a key (an X keysym such as "p", "shift+r", "Tab", "space"). X focus follows the
     * pointer here, so the pointer goes into the window first, and the key goes to no window in
     * particular: AWT ignores keys sent to a window directly.
     */
    void key(String keysym) throws IOException, InterruptedException {
        moveTo(300, 300);
        xdotool("key", keysym);
        pause();
    }

    private void moveTo(int x, int y) throws IOException, InterruptedException {
        xdotool("mousemove", "--window", window, Integer.toString(x), Integer.toString(y));
        Thread.sleep(30);
    }

    private static void pause() throws InterruptedException {
        Thread.sleep(150);
    }

    /** Waits for pictures/NAME to be written whole, and returns it. */
    Path awaitPicture(String name) throws InterruptedException, IOException {
        Path file = pictures.resolve(name);
        long end = System.currentTimeMillis() + TIMEOUT_MS;
        while (System.currentTimeMillis() < end) {
            if (Files.isRegularFile(file) && Files.size(file) > 0) {
                Thread.sleep(300);
                return file;
            }
            Thread.sleep(100);
        }
        throw new AssertionError(name + " was not written; pictures/ holds " + listPictures()
                + "; the sketch said: " + Files.readString(folder.resolve("sketch.log")));
    }

    List<String> listPictures() throws IOException {
        try (Stream<Path> files = Files.list(pictures)) {
            return files.map(p -> p.getFileName().toString()).sorted().toList();
        }
    }

    /** Where stage point (x, y) lies in a snapshot's picture: its JSON's "view" says. */
    static int[] inPicture(JSONObject data, double x, double y) {
        JSONObject view = data.getJSONObject("view");
        double scale = view.getDouble("scale");
        return new int[] {(int) Math.round(view.getDouble("x") + scale * x),
            (int) Math.round(view.getDouble("y") + scale * y)};
    }

    static BufferedImage image(Path file) throws IOException {
        BufferedImage image = ImageIO.read(file.toFile());
        assertTrue(image != null, file + " is no image");
        return image;
    }

    static JSONObject json(Path file) throws IOException {
        return JSONObject.parse(Files.readString(file, StandardCharsets.UTF_8));
    }

    private void xdotool(String... args) throws IOException, InterruptedException {
        List<String> command = new ArrayList<>(List.of("xdotool"));
        command.addAll(List.of(args));
        run(command.toArray(String[]::new));
    }

    private static String run(String... command) throws IOException, InterruptedException {
        Process p = new ProcessBuilder(command).redirectErrorStream(true).start();
        String out = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        if (!p.waitFor(10, TimeUnit.SECONDS)) {
            p.destroyForcibly();
        }
        return out;
    }

    private static boolean onPath(String program) {
        String path = System.getenv("PATH");
        return path != null && Stream.of(path.split(File.pathSeparator))
                .anyMatch(dir -> Files.isExecutable(Path.of(dir, program)));
    }

    @Override
    public void close() throws IOException, InterruptedException {
        sketch.destroy();
        if (!sketch.waitFor(5, TimeUnit.SECONDS)) {
            sketch.destroyForcibly().waitFor();
        }
        try (Stream<Path> files = Files.walk(folder)) {
            for (Path p : files.sorted(Comparator.reverseOrder()).toList()) {
                Files.delete(p);
            }
        }
    }

    /**
     * Types a key with the pointer left where it is (it must be in the window already): moving
     * it, even to where it is, reaches the sketch as a pointer move, which a mode may follow.
     */
    void keyInPlace(String keysym) throws IOException, InterruptedException {
        xdotool("key", keysym);
        pause();
    }

    /** Resizes the window by X, as a user dragging its corner would (there is no window manager under Xvfb). */
    void resize(int width, int height) throws IOException, InterruptedException {
        xdotool("windowsize", window, Integer.toString(width), Integer.toString(height));
        Thread.sleep(800);
    }

    /** Resizes the window to each size in turn, {@code gapsMs} apart (cycled), not waiting: a corner dragged fast. */
    void resizeBurst(List<int[]> sizes, int... gapsMs) throws IOException, InterruptedException {
        for (int k = 0; k < sizes.size(); k++) {
            xdotool("windowsize", window, Integer.toString(sizes.get(k)[0]), Integer.toString(sizes.get(k)[1]));
            Thread.sleep(gapsMs[k % gapsMs.length]);
        }
    }

    /** What the window shows on the X screen now, read back through XTEST (java.awt.Robot). */
    BufferedImage screen() throws IOException, InterruptedException, java.awt.AWTException {
        // "X=12\nY=34\nWIDTH=..." in the window's root coordinates
        java.util.Map<String, Integer> shell = new java.util.HashMap<>();
        for (String line : run("xdotool", "getwindowgeometry", "--shell", window).split("\n")) {
            String[] pair = line.trim().split("=");
            if (pair.length == 2) {
                shell.put(pair[0], Integer.parseInt(pair[1]));
            }
        }
        return new java.awt.Robot().createScreenCapture(new java.awt.Rectangle(
                shell.get("X"), shell.get("Y"), shell.get("WIDTH"), shell.get("HEIGHT")));
    }

    /** True when the sketch's JVM ended within {@code ms}, with its exit status 0 (ESC quits). */
    boolean endsWithin(long ms) throws InterruptedException {
        return sketch.waitFor(ms, TimeUnit.MILLISECONDS) && sketch.exitValue() == 0;
    }

    /** What the sketch has printed so far (its output and errors). */
    String log() throws IOException {
        return Files.readString(folder.resolve("sketch.log"));
    }
}
