package lagrange;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.net.URISyntaxException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;
import java.util.zip.ZipEntry;
import java.util.zip.ZipFile;
import org.junit.jupiter.api.Test;

/**
 * What the shaded jar may leave out (issue 27, item 17): ANTLR 2, which Processing's core
 * declares (for the PDE's preprocessor), is referred to by no class of the core nor of the
 * sketch, so the pom leaves it out of target/lagrange-neville.jar (0.45 MB). Were a class to
 * need it, this fails before the jar breaks. .ci/JarFigures.java checks the built jar itself.
 */
class JarContentsTest {

    private static final byte[] ANTLR = "antlr/".getBytes(StandardCharsets.US_ASCII);

    @Test
    void noClassOfProcessingsCoreNorOfTheSketchRefersToAntlr() throws IOException, URISyntaxException {
        Path core = Path.of(processing.core.PApplet.class.getProtectionDomain().getCodeSource().getLocation().toURI());
        List<String> referring = new ArrayList<>();
        int classes = 0;
        try (ZipFile jar = new ZipFile(core.toFile())) {
            for (ZipEntry entry : jar.stream().filter(e -> e.getName().endsWith(".class")).toList()) {
                classes++;
                if (contains(jar.getInputStream(entry).readAllBytes(), ANTLR)) {
                    referring.add(entry.getName());
                }
            }
        }
        assertTrue(classes > 100, "Processing's core read from " + core + ": " + classes + " classes");
        Path ours = Path.of(Neville.class.getProtectionDomain().getCodeSource().getLocation().toURI());
        try (Stream<Path> walk = Files.walk(ours)) {
            for (Path file : walk.filter(p -> p.toString().endsWith(".class")).toList()) {
                if (contains(Files.readAllBytes(file), ANTLR)) {
                    referring.add(file.toString());
                }
            }
        }
        assertEquals(List.of(), referring, "classes that name antlr/: then the jar needs ANTLR");
    }

    @Test
    void theShadedJarLeavesAntlrOut() throws IOException {
        String pom = Files.readString(Path.of("pom.xml"), StandardCharsets.UTF_8);
        assertTrue(pom.contains("<exclude>antlr:antlr</exclude>"), "the shade plugin's artifactSet excludes it");
    }

    private static boolean contains(byte[] bytes, byte[] part) {
        outer:
        for (int i = 0; i + part.length <= bytes.length; i++) {
            for (int k = 0; k < part.length; k++) {
                if (bytes[i + k] != part[k]) {
                    continue outer;
                }
            }
            return true;
        }
        return false;
    }
}
