package lagrange.web;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Set;
import java.util.TreeSet;
import java.util.stream.Collectors;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;

/**
 * The browser's faces, subset by .ci/web-fonts, hold every character the program can draw: each
 * one in a text of src/ or data/ (titles, captions, the lesson), and every printable ASCII and
 * Latin-1 one (an author's name); and they stay a small part of the page's download.
 */
class WebFontsTest {

    private static final Path FONTS = Path.of("web", "fonts");

    @Test
    void theFacesHoldEveryCharacterOfTheProgramsTexts() throws IOException {
        Set<Integer> held;
        try (Stream<String> lines = Files.lines(FONTS.resolve("characters.txt"))) {
            held = lines.filter(l -> !l.startsWith("#")).map(l -> Integer.parseInt(l, 16)).collect(Collectors.toSet());
        }
        Set<String> missing = new TreeSet<>();
        for (int c = 0x20; c <= 0x7E; c++) {
            check(held, c, "ASCII", missing);
        }
        for (int c = 0xA0; c <= 0xFF; c++) {
            check(held, c, "Latin-1", missing);
        }
        for (Path root : new Path[] {Path.of("src"), Path.of("data")}) {
            try (Stream<Path> files = Files.walk(root)) {
                for (Path file : files.filter(f -> f.toString().matches(".*\\.(java|json|md)")).toList()) {
                    Files.readString(file, StandardCharsets.UTF_8).codePoints().filter(c -> c > 0x7E)
                            .forEach(c -> check(held, c, file.toString(), missing));
                }
            }
        }
        assertTrue(missing.isEmpty(), "not in the web faces (run bash .ci/web-fonts): " + missing);
    }

    @Test
    void theFacesAreSmall() throws IOException {
        long total = 0;
        for (String face : new String[] {"DejaVuSans.woff2", "DejaVuSans-Bold.woff2", "DejaVuSansMono.woff2"}) {
            long size = Files.size(FONTS.resolve(face));
            assertTrue(size > 10_000 && size < 80_000, face + " is " + size + " bytes");
            total += size;
        }
        // the TTF files are 1.8 MB; the whole page may be 1.5 MB
        assertTrue(total < 200_000, "the three faces: " + total + " bytes");
    }

    private static void check(Set<Integer> held, int c, String where, Set<String> missing) {
        if (!held.contains(c)) {
            missing.add(String.format("U+%04X (%s)", c, where));
        }
    }
}
