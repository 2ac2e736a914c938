package lagrange.sketch;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.Comparator;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;
import lagrange.page.ProjectPage;
import lagrange.view.Header;
import org.junit.jupiter.api.Test;

/**
 * {@code --page}: the sketch writes the project page and ends, with no window; it runs here in
 * its own JVM, headless, so that a window it tried to open would end it with an error.
 */
class PageArgumentTest {

    private record Run(int status, String out, String err) {
    }

    private static Run sketch(Path folder, String... arguments) throws IOException, InterruptedException {
        String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        List<String> command = new java.util.ArrayList<>(List.of(java, "-Djava.awt.headless=true",
                "-cp", System.getProperty("java.class.path"), Sketch.class.getName()));
        command.addAll(List.of(arguments));
        Process p = new ProcessBuilder(command).directory(folder.toFile())
                .redirectOutput(folder.resolve("out.txt").toFile()).redirectError(folder.resolve("err.txt").toFile()).start();
        assertTrue(p.waitFor(60, TimeUnit.SECONDS), "the sketch ended");
        return new Run(p.exitValue(), Files.readString(folder.resolve("out.txt")), Files.readString(folder.resolve("err.txt")));
    }

    @Test
    void writesThePageAndEnds() throws IOException, InterruptedException {
        Path folder = Files.createTempDirectory("lagrange-page-argument-");
        try {
            Path data = Files.createDirectories(folder.resolve("data"));
            Files.copy(Path.of("data", Header.PICTURE_FILE), data.resolve(Header.PICTURE_FILE),
                    StandardCopyOption.REPLACE_EXISTING);
            Files.writeString(data.resolve(Header.AUTHOR_FILE), "{\"name\": \"Argument Test\", \"email\": \"a@example.org\"}");
            Path pictures = Files.createDirectories(folder.resolve("pictures"));
            Files.writeString(pictures.resolve("P004.json"), "{\"mode\": \"function plot\", \"n\": 3}");
            Files.copy(Path.of("data", Header.PICTURE_FILE), pictures.resolve("P004.jpg"));

            Run run = sketch(folder, ProjectPage.ARGUMENT);
            // the shipped silhouette as the face: said, and the page written all the same
            assertEquals(new Run(0, "wrote pictures/index.html with 1 snapshot: open it in a browser; but data/pic.jpg"
                    + " is still the shipped silhouette: put a picture of your face there\n", ""), run);
            String page = Files.readString(pictures.resolve("index.html"), StandardCharsets.UTF_8);
            assertTrue(page.contains("Argument Test") && page.contains("a@example.org")
                    && page.contains("function plot, 3 points"), page);

            Files.writeString(pictures.resolve("index.html"), "the student's own page");
            Run refused = sketch(folder, ProjectPage.ARGUMENT);
            assertEquals(1, refused.status());
            assertEquals("", refused.out());
            assertTrue(refused.err().startsWith("cannot write the page: pictures/index.html is not one the sketch wrote"),
                    refused.err());
        } finally {
            try (Stream<Path> files = Files.walk(folder)) {
                for (Path p : files.sorted(Comparator.reverseOrder()).toList()) {
                    Files.delete(p);
                }
            }
        }
    }
}
