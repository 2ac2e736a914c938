package lagrange.fuzz;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Map;
import java.util.concurrent.atomic.AtomicInteger;
import lagrange.files.ReadProblem;
import lagrange.window.Arguments;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.opentest4j.AssertionFailedError;

/** The fuzz targets' checks can fail: each is shown an answer it must reject, and one it must take. */
class FuzzOraclesTest {

    private static final Map<String, Object> PLOT = Map.of("mode", "function plot",
            "constraints", List.of(Map.of("t", 10.0, "y", 500.0), Map.of("t", 100.0)), "n", 2.0);

    @Test
    void aProblemMustNameAFieldTheFileHasOrAPlaceInIt() {
        Refusals.namesWhere(new ReadProblem("constraints[1].t", "is 1e999: a number here must be finite"), PLOT);
        Refusals.namesWhere(new ReadProblem("constraints[1].y", "is missing"), PLOT);
        Refusals.namesWhere(new ReadProblem("", "is not valid JSON at character 9: ',' expected"), null);
        Refusals.namesWhere(new ReadProblem("", "is not UTF-8 text: byte 0xC8 at offset 3 is no UTF-8 character"), null);
        Refusals.namesWhere(new ReadProblem("", "is UTF-16 text: save it as UTF-8"), null);
        assertThrows(AssertionFailedError.class, () -> Refusals.namesWhere(new ReadProblem("", "is bad"), null));
        assertThrows(AssertionFailedError.class, () -> Refusals.namesWhere(new ReadProblem("probe", "is 3"), PLOT));
        assertThrows(AssertionFailedError.class,
                () -> Refusals.namesWhere(new ReadProblem("constraints[2].t", "is missing"), PLOT));
        assertThrows(AssertionFailedError.class,
                () -> Refusals.namesWhere(new ReadProblem("constraints[0].t.x", "is missing"), PLOT));
        assertThrows(AssertionFailedError.class, () -> Refusals.namesWhere(new ReadProblem("n", "is 2"), List.of()));
    }

    @Test
    void aModesRefusalMustStartWithAFieldOfTheFile() {
        Refusals.namesAField("n is 2: it must be 1 to 1, the number of constraints", PLOT);
        Refusals.namesAField("constraints 0 and 1 have the same t = 10", PLOT);
        assertThrows(AssertionFailedError.class, () -> Refusals.namesAField("selected is 7", PLOT));
        assertThrows(AssertionFailedError.class, () -> Refusals.namesAField("", PLOT));
    }

    @Test
    void theExplanationsHtmlMayHoldOnlyWhatMarkdownMakes() {
        PageRules.explanation("<h3>A</h3>\n<p><a rel=\"nofollow\" href=\"https://x.org\">x</a> <img src=\"a.png\" alt=\"a\"></p>"
                + "<table><thead><tr><th align=\"left\">n</th></tr></thead></table>"
                + "<pre><code class=\"language-java\">x</code></pre><img src=\"data:image/png;base64,AA==\">");
        assertTrue(PageRules.isPicture("drawing.jpg"));
        assertTrue(!PageRules.isPicture("/\\\\example.org/a.png") && !PageRules.isPicture(" //example.org/a.png"));
        assertEquals("javascript", PageRules.scheme(" java\tscript:alert(1)"));
    }

    @ParameterizedTest
    @ValueSource(strings = {"<script>alert(1)</script>", "<p onclick=\"x\">p</p>", "<a href=\"javascript:alert(1)\">x</a>",
        "<a href=\" JaVa&#9;Script:alert(1)\">x</a>", "<a href=\"data:text/html,x\">x</a>", "<img src=\"//x.org/a.png\">",
        "<img src=\"https://x.org/a.png\">", "<img src=\"data:image/svg+xml;base64,AA\">", "<iframe src=\"a\"></iframe>",
        "<a rel=\"opener\" href=\"a\">x</a>", "<code class=\"x\">c</code>", "<h2>the page's own level</h2>"})
    void anythingElseFails(String html) {
        assertThrows(AssertionFailedError.class, () -> PageRules.explanation(html));
    }

    @Test
    void theBudgetFailsWhatIsGreedyTwiceAndForgivesTheFirstReadingsClassLoading() throws Exception {
        AtomicInteger readings = new AtomicInteger();
        byte[] kept = Budget.within("once", () -> readings.getAndIncrement() == 0 ? new byte[80 << 20] : new byte[1]);
        assertEquals(2, readings.get(), "timed once more");
        assertEquals(80 << 20, kept.length, "the first reading's result");
        AssertionFailedError greedy = assertThrows(AssertionFailedError.class,
                () -> Budget.within("greedy", () -> new byte[80 << 20]));
        assertTrue(greedy.getMessage().startsWith("greedy allocated 80 MB (80 MB the first time)"), greedy.getMessage());
    }

    @Test
    void theCommandLineWrittenBackAsksForTheSame() {
        for (List<String> line : List.<List<String>>of(List.of(), List.of("--size=1280x720", "a.json"), List.of("--present", "--display=2",
                "--lesson", "--page"), List.of("--lesson=my lesson"))) {
            Arguments asked = Arguments.parse(line);
            assertEquals(asked, Arguments.parse(ArgumentsFuzzTest.written(asked)), line.toString());
        }
        assertEquals(List.of("--size=1280x720", "a.json"),
                ArgumentsFuzzTest.written(Arguments.parse(List.of("a.json", "--size=1280x720"))));
    }
}
