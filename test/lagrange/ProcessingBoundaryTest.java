package lagrange;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;

/** Only src/lagrange/sketch/ imports Processing or AWT: every model and every view is plain Java. */
class ProcessingBoundaryTest {

    private static final Path SOURCES = Path.of("src", "lagrange");
    private static final Path SHELL = SOURCES.resolve("sketch");

    private static List<Path> javaFiles() throws IOException {
        try (Stream<Path> files = Files.walk(SOURCES)) {
            return files.filter(f -> f.toString().endsWith(".java")).sorted().toList();
        }
    }

    private static boolean importsProcessing(Path file) throws IOException {
        return Files.readAllLines(file).stream().anyMatch(line -> line.startsWith("import processing.")
                || line.startsWith("import java.awt.") || line.startsWith("import javax.swing."));
    }

    /** The views draw on the project's canvas: the shell is the PApplet, its adapter and little more. */
    @Test
    void theShellIsSmallAndOnlyThePageReadsPicturesWithImageIo() throws IOException {
        List<Path> shell = javaFiles().stream().filter(f -> f.startsWith(SHELL)).toList();
        assertTrue(shell.size() <= 8 && shell.size() >= 2, "the Processing shell: " + shell);
        List<Path> imageIo = javaFiles().stream().filter(f -> !f.startsWith(SHELL) && !f.startsWith(SOURCES.resolve("page")))
                .filter(f -> {
                    try {
                        return Files.readString(f).contains("import javax.imageio");
                    } catch (IOException e) {
                        throw new java.io.UncheckedIOException(e);
                    }
                }).toList();
        assertEquals(List.of(), imageIo);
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
