package lagrange.fuzz;

import static org.junit.jupiter.api.Assertions.assertEquals;

import com.code_intelligence.jazzer.junit.FuzzTest;
import java.io.File;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.util.LinkedHashMap;
import java.util.Map;
import lagrange.files.Json;
import lagrange.files.ReadProblem;
import lagrange.files.Snapshot;
import lagrange.files.SnapshotReader;
import org.junit.jupiter.api.extension.ExtendWith;

/**
 * A snapshot or an example, any bytes, opened as the window opens it: read (Json, then
 * SnapshotReader), restored into a fresh mode and drawn once. Within the budget, it is refused where it is
 * wrong ({@link Refusals}), or it opens to a state whose own snapshot, written as the sketch
 * writes it, opens again to the same state. {@link #anyFile} takes the bytes as a file of any
 * mode; each mode's own target reads them as JSON and sets the mode to its own, so that its
 * fuzzing spends no time on files of another.
 */
@ExtendWith(QuietReplay.class)
class SnapshotFuzzTest {

    /** One scratch file a test JVM, into which each input is written in turn. */
    private static File scratch;

    @FuzzTest
    void anyFile(byte[] file) throws Exception {
        File written = scratch(file);
        Object tree;
        try {
            tree = Budget.within("reading the file", () -> Json.read(written));
        } catch (ReadProblem notJson) {
            Refusals.namesWhere(notJson, null);
            return;
        }
        opens(tree);
    }

    @FuzzTest
    void plotSnapshot(byte[] file) throws Exception {
        asMode(file, SnapshotReader.PLOT);
    }

    @FuzzTest
    void curveSnapshot(byte[] file) throws Exception {
        asMode(file, SnapshotReader.CURVE);
    }

    @FuzzTest
    void animationSnapshot(byte[] file) throws Exception {
        asMode(file, SnapshotReader.ANIMATION);
    }

    @FuzzTest
    void samplesSnapshot(byte[] file) throws Exception {
        asMode(file, SnapshotReader.SAMPLES);
    }

    /** The bytes as JSON text with its "mode" set to {@code mode}, opened. */
    private static void asMode(byte[] file, String mode) throws Exception {
        Object tree;
        try {
            tree = Json.parse(new String(file, StandardCharsets.UTF_8));
        } catch (ReadProblem notJson) {
            Refusals.namesWhere(notJson, null);
            return;
        }
        if (tree instanceof Map<?, ?> fields) {
            Map<Object, Object> ofMode = new LinkedHashMap<>(fields);
            ofMode.put("mode", mode);
            tree = ofMode;
        }
        opens(tree);
    }

    /** The tree opened: refused where it is wrong, or opened to a state that its own snapshot opens to again. */
    static void opens(Object tree) throws Exception {
        Modes.Restored opened;
        try {
            // opened and drawn once, as the window's first frame after 'o' computes what the mode shows
            opened = Budget.within("opening the file and drawing it", () -> {
                Modes.Restored restored = Modes.restore(SnapshotReader.read(tree));
                restored.view().draw(new BlankCanvas());
                return restored;
            });
        } catch (ReadProblem wrong) {
            Refusals.namesWhere(wrong, tree);
            return;
        }
        if (!opened.refusal().isEmpty()) {
            Refusals.namesAField(opened.refusal(), tree);
            return;
        }
        String snapshot = opened.written();
        Snapshot again = SnapshotReader.read(Json.parse(snapshot));
        Modes.Restored reopened = Modes.restore(again);
        assertEquals("", reopened.refusal(), "its own snapshot refused: " + snapshot);
        // the message is made only on a failure, and from the tree as Java prints it: a tree read from a file
        // may hold numbers no JSON writes (1e999 in a field no reader reads, found by samplesSnapshot)
        assertEquals(snapshot, reopened.written(), () -> "opened from " + tree);
    }

    private static synchronized File scratch(byte[] bytes) throws IOException {
        if (scratch == null) {
            scratch = File.createTempFile("fuzz-snapshot", ".json");
            scratch.deleteOnExit();
        }
        Files.write(scratch.toPath(), bytes);
        return scratch;
    }
}
