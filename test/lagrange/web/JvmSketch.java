package lagrange.web;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Comparator;
import java.util.stream.Stream;
import lagrange.files.ReadProblem;
import lagrange.files.StateLink;
import lagrange.page.AppletCopy;
import lagrange.view.Key;

/**
 * The sketch on the JVM, as the desktop runs its views: a {@link WebSketch} on a fresh folder
 * holding a copy of the project's data/ and no pictures, never drawn, so that its stage is the
 * identity (stage units are the pixels its events take). What the page shows for the same
 * inputs must be what this says: the same status lines, messages and JSON, to the character.
 */
final class JvmSketch implements AutoCloseable {

    final Path working;
    final WebSketch sketch;

    JvmSketch() {
        try {
            working = Files.createTempDirectory("lagrange-jvm-sketch-");
            AppletCopy.copyTree(Path.of("data"), working.resolve("data"));
        } catch (IOException unreadable) {
            throw new UncheckedIOException(unreadable);
        }
        sketch = new WebSketch(working.toFile());
    }

    /** Types each character as the page's keyboard would. */
    JvmSketch type(String keys) {
        for (char c : keys.toCharArray()) {
            sketch.key(Key.typed(c), 0);
        }
        return this;
    }

    JvmSketch key(Key key) {
        sketch.key(key, 0);
        return this;
    }

    /** The status line as the page's live region says it. */
    String spokenStatus() {
        return sketch.session().modeName() + ": " + sketch.session().status().replace('\n', ' ');
    }

    /** The snapshot's JSON as a link holds it: compact. */
    String compactJson() {
        return StateLink.compact(sketch.session().snapshot().toString());
    }

    /** The JSON a link of the page holds. */
    static String linked(String link) {
        try {
            return StateLink.decode(link.substring(link.indexOf('#') + 1));
        } catch (ReadProblem bad) {
            throw new AssertionError("the page's link does not decode: " + bad.getMessage(), bad);
        }
    }

    @Override
    public void close() throws IOException {
        try (Stream<Path> tree = Files.walk(working)) {
            for (Path p : tree.sorted(Comparator.reverseOrder()).toList()) {
                Files.deleteIfExists(p);
            }
        }
    }
}
