package lagrange.view;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.File;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Map;
import java.util.stream.Stream;
import lagrange.animation.AnimationModel;
import lagrange.animation.Keyframe;
import lagrange.curve.SubdivisionCurve;
import lagrange.files.Json;
import lagrange.mode.Area;
import lagrange.plot.FunctionPlot;
import lagrange.samples.FunctionSamples;
import lagrange.sketch.Console;
import lagrange.view.animation.AnimationView;
import lagrange.view.curve.SubdivisionCurveView;
import lagrange.view.plot.FunctionPlotView;
import lagrange.view.samples.FunctionSamplesView;
import lagrange.window.Layout;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/** Opening files into the three modes: every example, the 'o' order, and every kind of bad file. */
public class OpenerTest {

    static final Path EXAMPLES = Path.of("data", "examples");
    /** The function-samples mode's figures, which a file holds but the mode computes. */
    private static final List<String> DERIVED = List.of("maxError", "lebesgue");

    @TempDir
    Path folder;

    final FunctionPlot plot = new FunctionPlot(Layout.STAGE, area());
    final SubdivisionCurve curve = new SubdivisionCurve(area());
    final AnimationModel animation = AnimationView.model(Layout.STAGE, Layout.STAGE);
    public final FunctionSamples samples = new FunctionSamples(area());
    public final List<View> views = List.of(new FunctionPlotView(plot, Offscreen.FONTS),
            new SubdivisionCurveView(curve, Offscreen.FONTS),
            new AnimationView(animation, Offscreen.FONTS, Layout.STAGE, Layout.STAGE),
            new FunctionSamplesView(samples, Offscreen.FONTS));

    public static Area area() {
        return Header.freeArea(Layout.STAGE, Layout.STAGE, NumberedDisk.DIAMETER / 2);
    }

    private Opener opener(Path examples, Path pictures) {
        return new Opener(examples.toFile(), pictures.toFile(), views);
    }

    private List<String> snapshots() {
        return views.stream().map(v -> v.snapshot().toString()).toList();
    }

    private static List<Path> examples() throws IOException {
        try (Stream<Path> files = Files.list(EXAMPLES)) {
            return files.filter(p -> p.toString().endsWith(".json")).sorted().toList();
        }
    }

    @Test
    void everyExampleOpensInItsModeWithItsTitleAndEverythingItHolds() throws IOException, lagrange.files.ReadProblem {
        List<Path> examples = examples();
        assertEquals(9, examples.size(), "the lecture's examples and Runge's two: " + examples);
        for (Path file : examples) {
            Map<?, ?> tree = (Map<?, ?>) Json.parse(Files.readString(file));
            Opener.Opened opened = opener(EXAMPLES, folder).open(file.toFile());
            assertEquals("opened examples/" + file.getFileName() + ": " + tree.get("title"), opened.message());
            View view = views.get(opened.view());
            assertEquals(tree.get("mode"), view.mode().name(), file.toString());
            // what the view writes now is what the file holds, all but the title
            Map<?, ?> written = (Map<?, ?>) view.snapshot().tree();
            for (Object field : written.keySet()) {
                if (DERIVED.contains(field) && tree.containsKey(field)) {
                    // computed over the plot's columns: the same, unless the stage changed its size
                    assertEquals((Double) tree.get(field), (Double) written.get(field), 1e-3 * (Double) tree.get(field),
                            file + ": " + field);
                } else if (tree.containsKey(field) && !field.equals("keyframes")) {
                    assertEquals(tree.get(field), written.get(field), file + ": " + field);
                }
            }
            assertEquals("", view.mode().message().startsWith("click") ? "" : view.mode().message(), file.toString());
        }
    }

    @Test
    void practiceProblemsThreeAndFourReadTheirWeightsAtTheImageOfZero() {
        opener(EXAMPLES, folder).open(EXAMPLES.resolve("4-practice-3-cubic-smoothing.json").toFile());
        double[] ys = {plot.y(0), plot.y(1), plot.y(2), plot.y(3)};
        assertEquals(-ys[0] / 6 + 2 * ys[1] / 3 + 2 * ys[2] / 3 - ys[3] / 6, plot.curve()[300], 1e-9);
        assertArrayEquals(new double[] {100, 200, 400, 500}, new double[] {plot.t(0), plot.t(1), plot.t(2), plot.t(3)});
        opener(EXAMPLES, folder).open(EXAMPLES.resolve("5-practice-4-cubic-subdivision.json").toFile());
        ys = new double[] {plot.y(0), plot.y(1), plot.y(2), plot.y(3)};
        assertEquals((-ys[0] + 9 * ys[1] + 9 * ys[2] - ys[3]) / 16, plot.curve()[300], 1e-9);
        assertArrayEquals(new double[] {150, 250, 350, 450}, new double[] {plot.t(0), plot.t(1), plot.t(2), plot.t(3)});
    }

    @Test
    void practiceProblemFiveHasSixConstraintsAtTheLecturesSpacing() {
        opener(EXAMPLES, folder).open(EXAMPLES.resolve("6-practice-5-c2-fit.json").toFile());
        double a = 150;
        double e = 450;
        double d = 50;
        assertArrayEquals(new double[] {a - d, a, a + d, e - d, e, e + d},
                new double[] {plot.t(0), plot.t(1), plot.t(2), plot.t(3), plot.t(4), plot.t(5)});
        assertEquals(6, plot.n());
        assertNotNull(plot.curve());
    }

    @Test
    void practiceProblemsOneAndTwoMoveAsTheLectureSays() {
        opener(EXAMPLES, folder).open(EXAMPLES.resolve("2-practice-1-constant-speed.json").toFile());
        Keyframe a = animation.keyframes().get(0);
        Keyframe b = animation.keyframes().get(1);
        Keyframe halfway = animation.pose().orElseThrow();
        assertEquals((a.x() + b.x()) / 2, halfway.x(), 1e-12, "P(t) = A + (t - a)/(b - a) AB at t = 1 of 0..2");
        assertEquals((a.y() + b.y()) / 2, halfway.y(), 1e-12);
        opener(EXAMPLES, folder).open(EXAMPLES.resolve("3-practice-2-parabola.json").toFile());
        assertEquals(3, animation.keyframes().size());
        // the parabola through (0, 420), (1, 150), (2, 420) at t = 0.5
        assertEquals(420 * 0.375 + 150 * 0.75 - 420 * 0.125, animation.pose().orElseThrow().y(), 1e-12);
    }

    @Test
    void oOpensTheExamplesThenTheSnapshotsNewestFirstAndStartsOver() throws IOException {
        Path pictures = Files.createDirectories(folder.resolve("pictures"));
        Files.writeString(pictures.resolve("P000.json"), views.get(1).snapshot().toString());
        curve.press(200, 200);
        Files.writeString(pictures.resolve("P001.json"), views.get(1).snapshot().toString());
        Opener opener = opener(EXAMPLES, pictures);
        String first = opener.next().message();
        assertTrue(first.startsWith("opened examples/1-part-a-five-points.json: Part A"), first);
        for (int i = 1; i < examples().size(); i++) {
            assertTrue(opener.next().message().startsWith("opened examples/"));
        }
        assertEquals("opened pictures/P001.json", opener.next().message());
        assertEquals(1, curve.size(), "P001 holds one point");
        assertEquals("opened pictures/P000.json", opener.next().message());
        assertEquals(0, curve.size());
        assertEquals(first, opener.next().message());
    }

    @Test
    void withNothingToOpenOSaysSo() {
        Opener.Opened opened = opener(folder.resolve("none"), folder.resolve("neither")).next();
        assertEquals(-1, opened.view());
        assertTrue(opened.message().startsWith("nothing to open"), opened.message());
    }

    private static String lecturePlot(String constraints) {
        return "{\"format\": 1, \"mode\": \"function plot\", \"n\": 2, \"method\": \"recursive\", \"constraints\": "
                + constraints + "}";
    }

    /** Each bad file: its message names the file and what is wrong, and nothing changes, on screen or on disk. */
    @ParameterizedTest(name = "{0}")
    @CsvSource(delimiter = '|', textBlock = """
        missing file          |                                                        | does not exist
        empty file            | ''                                                     | is not valid JSON
        invalid JSON          | {"mode": "animation",                                  | is not valid JSON
        an array, no object   | [1, 2]                                                 | is not a JSON object {...}
        unknown mode          | {"mode": "painting"}                                   | mode is "painting": the modes are
        unknown format        | {"format": 2, "mode": "animation"}                     | format is 2: this sketch reads format 1
        missing field         | {"format": 1, "mode": "curve by subdivision", "points": []} | levels is missing
        wrong-typed field     | {"mode": "curve by subdivision", "points": [], "levels": "3"} | levels is the text "3", not a number
        NaN                   | {"mode": "curve by subdivision", "points": [{"x": NaN, "y": 1}], "levels": 3} | is not valid JSON at character 51: a value expected
        two constraints, one t | LECTURE [{"t": 100, "y": 200}, {"t": 100, "y": 300}]   | constraints 0 and 1 have the same t = 100
        more points than allowed | ELEVEN                                              | constraints: a plot has 1 to 10 points (keys 0-9), not 11
        off the window        | LECTURE [{"t": 100, "y": 200}, {"t": 1e6, "y": 300}]   | constraints[1] at (1000000, 300) is off the window (0..599 x 0..599)
        y = 1e308, exactly    | LECTURE [{"t": 100, "y": 200}, {"t": 10, "y": 1e308}]  | constraints[1] at (10, 1.0E308) is off the window
        too many keyframes    | KEYFRAMES                                              | keyframes: at most 10 keyframes, not 11
        """)
    void aBadFileSaysWhatIsWrongAndChangesNothing(String bad, String content, String reason) throws IOException {
        Path pictures = Files.createDirectories(folder.resolve("pictures"));
        Files.writeString(pictures.resolve("P000.json"), "{}");
        Path file = pictures.resolve("bad.json");
        if (content != null) {
            Files.writeString(file, text(content), StandardCharsets.UTF_8);
        }
        byte[] before = content == null ? null : Files.readAllBytes(file);
        List<String> state = snapshots();
        Console.Said<Opener.Opened> said = Console.capture(() -> opener(EXAMPLES, pictures).open(file.toFile()));
        Opener.Opened opened = said.value();
        assertEquals(opened.message() + System.lineSeparator(), said.printed(), "one line on the console, the same");
        assertEquals(-1, opened.view(), bad);
        assertTrue(opened.message().startsWith("cannot open pictures/bad.json: "), opened.message());
        assertTrue(opened.message().contains(reason), opened.message());
        assertTrue(opened.message().endsWith("; nothing changed"), opened.message());
        assertEquals(state, snapshots(), "every mode as it was");
        try (Stream<Path> files = Files.list(pictures)) {
            assertEquals(content == null ? List.of("P000.json") : List.of("P000.json", "bad.json"),
                    files.map(p -> p.getFileName().toString()).sorted().toList(), "no file written");
        }
        if (content != null) {
            assertArrayEquals(before, Files.readAllBytes(file), "the bad file as it was");
        }
    }

    private static String text(String content) {
        if (content.startsWith("LECTURE ")) {
            return lecturePlot(content.substring("LECTURE ".length()));
        }
        if (content.equals("ELEVEN")) {
            String[] eleven = new String[11];
            Arrays.setAll(eleven, i -> "{\"t\": " + (20 + 50 * i) + ", \"y\": 300}");
            return lecturePlot("[" + String.join(", ", eleven) + "]");
        }
        if (content.equals("KEYFRAMES")) {
            String[] eleven = new String[11];
            Arrays.setAll(eleven, i -> "{\"time\": " + i + ", \"x\": 100, \"y\": 200, \"radius\": 20, \"red\": 0, "
                    + "\"green\": 0, \"blue\": 0, \"angle\": 0}");
            return "{\"format\": 1, \"mode\": \"animation\", \"scheme\": \"global\", \"time\": 0, \"playing\": false, "
                    + "\"keyframes\": [" + String.join(", ", eleven) + "]}";
        }
        return content;
    }

    @Test
    void aFileThatIsAFolderCannotBeRead() throws IOException {
        Path dir = Files.createDirectories(folder.resolve("pictures/P000.json"));
        String message = Console.capture(() -> opener(EXAMPLES, folder).open(dir.toFile())).value().message();
        assertEquals("cannot open pictures/P000.json: cannot be read; nothing changed", message);
    }

    @Test
    void theTreeOfTheJsonIsPlainJava() throws lagrange.files.ReadProblem {
        Object tree = Json.parse("{\"a\": 1, \"b\": [2.5, null, true, \"x\", {\"c\": -3}], \"d\": 12345678901}");
        assertEquals(Map.of("a", 1.0, "b", Arrays.asList(2.5, null, true, "x", Map.of("c", -3.0)),
                "d", 12345678901.0), tree);
        assertFalse(((Map<?, ?>) tree).containsKey("e"));
    }
}
