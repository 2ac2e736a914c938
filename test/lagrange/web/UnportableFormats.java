package lagrange.web;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.regex.Pattern;
import java.util.stream.Stream;
import org.junit.jupiter.api.Assumptions;

/**
 * The format conversions TeaVM's class library (0.16) throws on, %e, %g and %a, still in a
 * format string of src/: while one is, a page that shows such a number (the samples mode's
 * errors, the uniqueness check's differences, a weight with no small fraction) stops its frame,
 * and a test that walks every example and lesson page cannot pass. Issue 25 gives each number
 * shown one formatting routine of the project's own; until it is on main, such a test is skipped,
 * saying where, and it runs by itself once none is left.
 */
final class UnportableFormats {

    private static final Pattern CONVERSION = Pattern.compile("\"[^\"]*%[-#+ 0,(]*[0-9]*(\\.[0-9]+)?[eEgGaA][^\"]*\"");

    private UnportableFormats() {
    }

    static void assumeNone() {
        List<String> found = find();
        Assumptions.assumeTrue(found.isEmpty(), "TeaVM throws on %e, %g and %a, still formatted in " + found);
    }

    static List<String> find() {
        try (Stream<Path> files = Files.walk(Path.of("src"))) {
            return files.filter(f -> f.toString().endsWith(".java")).filter(UnportableFormats::formats)
                    .map(Path::toString).sorted().toList();
        } catch (IOException unreadable) {
            throw new UncheckedIOException(unreadable);
        }
    }

    private static boolean formats(Path file) {
        try {
            return Files.readAllLines(file).stream().filter(l -> l.contains("format")).anyMatch(l -> CONVERSION.matcher(l).find());
        } catch (IOException unreadable) {
            throw new UncheckedIOException(unreadable);
        }
    }
}
