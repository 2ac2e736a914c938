package lagrange.page;

import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.io.File;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;
import org.junit.jupiter.api.Assumptions;

/**
 * Debian's chromium, headless, run once per call with a fresh profile and nothing from the
 * network: it prints a page's DOM after its scripts ran, or takes its screenshot.
 */
public final class Chromium {

    private static final String PROGRAM = "chromium";
    private static final long TIMEOUT_SECONDS = 90;

    private Chromium() {
    }

    /** Skips the test without chromium, except in CI, where the browser test must run. */
    public static void require() {
        boolean found = onPath();
        if (!found && "true".equals(System.getenv("CI"))) {
            fail("CI must run the browser test: install Debian's chromium (see .ci/run)");
        }
        Assumptions.assumeTrue(found, "no chromium on the PATH: the browser test is skipped");
    }

    /** The DOM of {@code page} once it and its frames have loaded and its scripts have run. */
    static String dumpDom(Path page) throws IOException, InterruptedException {
        return run(page, List.of("--dump-dom"), null);
    }

    /** A screenshot of {@code page} in a window of width x height CSS pixels, at one pixel per CSS pixel. */
    public static void screenshot(Path page, int width, int height, Path png) throws IOException, InterruptedException {
        run(page, List.of("--screenshot=" + png, "--window-size=" + width + "," + height,
                "--force-device-scale-factor=1", "--hide-scrollbars"), png);
        assertTrue(Files.size(png) > 0, "chromium wrote no screenshot");
    }

    private static String run(Path page, List<String> what, Path output) throws IOException, InterruptedException {
        Path profile = Files.createTempDirectory("lagrange-chromium-");
        Path log = profile.resolveSibling(profile.getFileName() + ".log");
        try {
            List<String> command = new ArrayList<>(List.of(PROGRAM, "--headless", "--no-sandbox", "--disable-gpu",
                    "--disable-background-networking", "--disable-component-update", "--disable-sync", "--no-first-run",
                    "--user-data-dir=" + profile, "--allow-file-access-from-files", "--virtual-time-budget=5000"));
            command.addAll(what);
            command.add(page.toUri().toString());
            Process chromium = new ProcessBuilder(command).redirectError(log.toFile()).start();
            byte[] out = chromium.getInputStream().readAllBytes();
            if (!chromium.waitFor(TIMEOUT_SECONDS, TimeUnit.SECONDS)) {
                chromium.destroyForcibly().waitFor();
                fail("chromium did not end within " + TIMEOUT_SECONDS + " s");
            }
            if (chromium.exitValue() != 0 || output != null && !Files.isRegularFile(output)) {
                fail("chromium failed (" + chromium.exitValue() + "): " + Files.readString(log, StandardCharsets.UTF_8));
            }
            return new String(out, StandardCharsets.UTF_8);
        } finally {
            delete(profile);
            Files.deleteIfExists(log);
        }
    }

    private static void delete(Path folder) throws IOException {
        try (Stream<Path> files = Files.walk(folder)) {
            for (Path p : files.sorted(Comparator.reverseOrder()).toList()) {
                Files.deleteIfExists(p);
            }
        }
    }

    private static boolean onPath() {
        String path = System.getenv("PATH");
        return path != null && Stream.of(path.split(File.pathSeparator))
                .anyMatch(dir -> Files.isExecutable(Path.of(dir, PROGRAM)));
    }
}
