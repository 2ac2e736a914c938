package lagrange;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;

/** Only src/lagrange/sketch/ and the folders in it import Processing: every model is plain Java. */
class ProcessingBoundaryTest {

    private static final Path SOURCES = Path.of("src", "lagrange");
    private static final Path SHELL = SOURCES.resolve("sketch");

    private static List<Path> javaFiles() throws IOException {
        try (Stream<Path> files = Files.walk(SOURCES)) {
            return files.filter(f -> f.toString().endsWith(".java")).sorted().toList();
        }
    }

    private static boolean importsProcessing(Path file) throws IOException {
        return Files.readAllLines(file).stream().anyMatch(line -> line.startsWith("import processing."));
    }

    @Test
    void nothingOutsideTheShellImportsProcessing() throws IOException {
        List<Path> files = javaFiles();
        assertTrue(files.size() > 50, "the sources are there: " + files.size());
        List<Path> outside = files.stream().filter(f -> !f.startsWith(SHELL)).filter(f -> {
            try {
                return importsProcessing(f);
            } catch (IOException e) {
                throw new java.io.UncheckedIOException(e);
            }
        }).toList();
        assertEquals(List.of(), outside);
        assertTrue(importsProcessing(SHELL.resolve("Sketch.java")), "the check sees an import where there is one");
    }
}
