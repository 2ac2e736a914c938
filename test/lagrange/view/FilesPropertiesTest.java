package lagrange.view;

import static lagrange.view.JsonTrees.REMOVE;
import static lagrange.view.JsonTrees.json;
import static lagrange.view.JsonTrees.paths;
import static lagrange.view.JsonTrees.with;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeSet;
import java.util.stream.Stream;
import lagrange.files.Json;
import lagrange.sketch.Console;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import net.jqwik.api.constraints.IntRange;

/**
 * Any file at all is refused with a message that names a field or a bound, or opened, never
 * thrown past the reader and never changed in silence: random bytes, a random JSON value at
 * every field of each mode's format, and random truncations of valid snapshots.
 */
class FilesPropertiesTest {

    /** What a refusal may name when it names no field: the bounds and the file as a whole. */
    private static final List<String> BOUNDS = List.of("bytes", "nests deeper", "text longer", "items",
            "number or word", "not valid JSON", "UTF", "not text", "JSON object");
    /** Fields the sketch derives or does not read back: the snapshot need not repeat them. */
    private static final Set<String> NOT_READ = Set.of("title", "tableau", "weights", "format", "maxError", "lebesgue",
            "view");

    /** The valid files: every example, and each mode's snapshot in a fresh window. */
    private static final List<Map<?, ?>> VALID = valid();
    private static final Set<String> FIELDS = fields();
    /** A fresh window's snapshots, which a refused file leaves as they are. */
    private static final List<String> FRESH = new OpenerTest().views.stream().map(v -> v.snapshot().toString()).toList();

    private static List<Map<?, ?>> valid() {
        List<Map<?, ?>> trees = new ArrayList<>();
        try (Stream<Path> files = Files.list(OpenerTest.EXAMPLES)) {
            for (Path file : files.sorted().toList()) {
                trees.add((Map<?, ?>) Json.parse(Files.readString(file)));
            }
        } catch (IOException | lagrange.files.ReadProblem unreadable) {
            throw new IllegalStateException(unreadable);
        }
        new OpenerTest().views.forEach(v -> trees.add((Map<?, ?>) v.snapshot().tree()));
        return trees;
    }

    private static Set<String> fields() {
        Set<String> names = new TreeSet<>(List.of("format", "mode", "title", "jSpline", "s", "shown", "global",
                "parametrization", "probe", "level", "selected", "angle", "angleRadians"));
        VALID.forEach(tree -> paths(tree, List.of(), new ArrayList<>()).forEach(path -> path.stream()
                .filter(String.class::isInstance).forEach(key -> names.add((String) key))));
        return names;
    }

    @Provide
    Arbitrary<Object> values() {
        return Arbitraries.oneOf(
                Arbitraries.doubles().between(-1e308, 1e308).map(d -> (Object) d),
                Arbitraries.integers().between(-20, 700).map(i -> (Object) (double) i),
                Arbitraries.of(0.33, 0.5, -0.5, 1e308, -1e308, 599.5, 3.0, 7.0, 9.0, 5000.0, 2.5, 1e-300, 12.25)
                        .map(d -> (Object) d),
                Arbitraries.of("recursive", "iterative", "global", "local", "chordal", "uniform", "centripetal",
                        "animation", "curve by subdivision", "function plot", "", "x", "3").map(s -> (Object) s),
                Arbitraries.strings().ofMaxLength(6).map(s -> (Object) s),
                Arbitraries.of(true, false).map(b -> (Object) b),
                Arbitraries.of(REMOVE, List.of(), List.of(1.0), Map.of(), Map.of("x", 1.0)),
                Arbitraries.just(null));
    }

    /** Opens the text in a fresh window's views and checks what came of it. */
    private static void openAndCheck(byte[] bytes, Map<?, ?> written) throws IOException {
        Path file = Files.createTempFile("lagrange-any-", ".json");
        try {
            Files.write(file, bytes);
            OpenerTest fresh = new OpenerTest();
            Console.Said<Opener.Opened> said = Console.capture(() -> new Opener(file.getParent().resolve("none").toFile(),
                    file.getParent().resolve("none").toFile(), fresh.views).open(file.toFile()));
            Opener.Opened opened = said.value();
            if (opened.view() < 0) {
                assertRefusedByName(opened.message());
                assertEquals(opened.message() + System.lineSeparator(), said.printed());
                assertEquals(FRESH, fresh.views.stream().map(v -> v.snapshot().toString()).toList(), "nothing changed");
                return;
            }
            assertEquals("", said.printed(), "an opened file prints nothing");
            View view = fresh.views.get(opened.view());
            if (written != null && !view.mode().message().contains(" moved from ")) {
                assertSame(written, view.snapshot().tree(), "");
            }
        } finally {
            Files.delete(file);
        }
    }

    private static void assertRefusedByName(String message) {
        assertTrue(message.startsWith("cannot open ") && message.endsWith("; nothing changed"), message);
        String why = message.substring(message.indexOf(": ") + 2);
        boolean named = BOUNDS.stream().anyMatch(why::contains)
                || FIELDS.stream().anyMatch(field -> why.matches("(?s).*\\b" + field + "\\b.*"));
        assertTrue(named, "names a field or a bound: " + message);
    }

    /** The snapshot holds every value of the file that it writes, as the file wrote it (numbers by value). */
    private static void assertSame(Object file, Object snapshot, String at) {
        if (file instanceof Map<?, ?> f && snapshot instanceof Map<?, ?> s) {
            for (Object key : f.keySet()) {
                // null is as absent (the format says so of every optional field): the default then
                if (s.containsKey(key) && f.get(key) != null && !NOT_READ.contains(key)) {
                    assertSame(f.get(key), s.get(key), at + "." + key);
                }
            }
        } else if (file instanceof List<?> f && snapshot instanceof List<?> s) {
            assertEquals(f.size(), s.size(), at + " changed in silence");
            for (int i = 0; i < f.size(); i++) {
                assertSame(f.get(i), s.get(i), at + "[" + i + "]");
            }
        } else if (file instanceof Double f && snapshot instanceof Double s) {
            assertTrue(f.doubleValue() == s.doubleValue(), at + " is " + f + " in the file, " + s + " opened");
        } else {
            assertEquals(file, snapshot, at + " changed in silence");
        }
    }

    @Property(tries = 200)
    void aRandomValueAtAnyFieldIsRefusedByNameOrOpenedAsWritten(@ForAll @IntRange(min = 0, max = 1000) int which,
            @ForAll @IntRange(min = 0, max = 100_000) int where, @ForAll("values") Object value) throws IOException {
        Map<?, ?> valid = VALID.get(which % VALID.size());
        List<List<Object>> paths = paths(valid, List.of(), new ArrayList<>());
        List<Object> path = paths.get(where % paths.size());
        Object changed = with(valid, path, value);
        openAndCheck(json(changed).getBytes(StandardCharsets.UTF_8), (Map<?, ?>) changed);
    }

    @Property(tries = 200)
    void aTruncatedSnapshotIsRefusedByNameOrOpensAsItReads(@ForAll @IntRange(min = 0, max = 1000) int which,
            @ForAll @IntRange(min = 0, max = 100_000) int cut) throws IOException {
        String text = json(VALID.get(which % VALID.size()));
        openAndCheck(text.substring(0, cut % text.length()).getBytes(StandardCharsets.UTF_8), null);
    }

    @Property(tries = 200)
    void randomBytesAreRefusedByName(@ForAll("bytes") byte[] bytes) throws IOException {
        openAndCheck(bytes, null);
    }

    @Provide
    Arbitrary<byte[]> bytes() {
        return Arbitraries.bytes().array(byte[].class).ofMaxSize(300);
    }

    /** Values at the edges of the formats' rules, tried at every field that is read. */
    private static final List<Object> TRICKY = java.util.Arrays.asList(0.33, 5000.0, 9.0, 1e308, -1.0, 599.5, 20.0,
            100.0, 0.0, "x", null, List.of(), Map.of(), true, REMOVE);

    @net.jqwik.api.Example
    void everyFieldOfEachFormatTakesEachTrickyValue() throws IOException {
        for (Map<?, ?> valid : VALID) {
            for (List<Object> path : paths(valid, List.of(), new ArrayList<>())) {
                // the derived fields are not read; of an array's items the first stands for the rest (the random property tries the others)
                boolean read = path.stream().noneMatch(NOT_READ::contains)
                        && path.stream().noneMatch(key -> key instanceof Integer i && i > 0);
                for (Object value : read ? TRICKY : List.of()) {
                    Object changed = with(valid, path, value);
                    openAndCheck(json(changed).getBytes(StandardCharsets.UTF_8), (Map<?, ?>) changed);
                }
            }
        }
    }

    @Property(tries = 100)
    void everyValidFileOpensAsWritten(@ForAll @IntRange(min = 0, max = 1000) int which) throws IOException {
        Map<?, ?> valid = VALID.get(which % VALID.size());
        openAndCheck(json(valid).getBytes(StandardCharsets.UTF_8), valid);
    }
}
