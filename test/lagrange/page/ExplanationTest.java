package lagrange.page;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/** The typed explanation's Markdown as HTML: its blocks, its inline marks, and nothing else. */
class ExplanationTest {

    @Test
    void paragraphsAreSplitByBlankLinesAndTheirLinesJoined() {
        assertEquals("<p>one two</p>\n<p>three</p>\n", Explanation.html("one\n  two\n\n\nthree\n"));
        assertEquals("", Explanation.html("\n  \n"));
    }

    @Test
    void headingsStartBelowThePagesOwn() {
        assertEquals("<h3>A</h3>\n<h4>B</h4>\n<h5>C</h5>\n<p>#### D</p>\n<p>#E</p>\n",
                Explanation.html("# A\n## B ##\n### C\n#### D\n\n#E"));
        assertEquals("<p>x</p>\n<h3>T</h3>\n<p>y</p>\n", Explanation.html("x\n# T\ny"), "a heading ends a paragraph");
    }

    @Test
    void listsOfBothKinds() {
        assertEquals("<ul>\n<li>a b</li>\n<li>c</li>\n</ul>\n<ol>\n<li>d</li>\n<li>e</li>\n</ol>\n<p>f</p>\n",
                Explanation.html("- a\n  b\n* c\n1. d\n2) e\n\nf"));
        assertEquals("<p>p</p>\n<ul>\n<li>a</li>\n</ul>\n", Explanation.html("p\n- a"), "an item ends a paragraph");
        assertEquals("<ul>\n<li>a</li>\n</ul>\n<h3>H</h3>\n", Explanation.html("- a\n# H"), "a heading ends a list");
        assertEquals("<p>-a 1.b</p>\n", Explanation.html("-a\n1.b"), "no space, no item");
    }

    @Test
    void fencedCodeIsShownAsTypedAndEndsAtItsFence() {
        assertEquals("<p>p</p>\n<pre><code>f(i, t, i) = P_i\n  if a &lt; b &amp;&amp; **c**</code></pre>\n<p>after</p>\n",
                Explanation.html("p\n```\nf(i, t, i) = P_i\n  if a < b && **c**   \n```\nafter"));
        assertEquals("<ul>\n<li>a</li>\n</ul>\n<pre><code>x</code></pre>\n", Explanation.html("- a\n```java\nx"),
                "an unclosed fence runs to the end");
    }

    @ParameterizedTest
    @CsvSource(delimiter = '|', quoteCharacter = '"', value = {
        "`P(t)` and `a<b`             | <code>P(t)</code> and <code>a&lt;b</code>",
        "**strong** and _em_          | <strong>strong</strong> and <em>em</em>",
        "**a** b **c**                | <strong>a</strong> b <strong>c</strong>",
        "**x**                        | <strong>x</strong>",
        "**x y** z                    | <strong>x y</strong> z",
        "_a_ b _c d_                  | <em>a</em> b <em>c d</em>",
        "_x_                          | <em>x</em>",
        "s * P1 + (1 - s) * P0        | s * P1 + (1 - s) * P0",
        "t_i and t_{i+1} and P_0      | t_i and t_{i+1} and P_0",
        "** not strong **             | ** not strong **",
        "_ not em _                   | _ not em _",
        "`**not strong**`             | <code>**not strong**</code>",
        "a ` b                        | a ` b",
        "<script>alert(1)</script>    | &lt;script&gt;alert(1)&lt;/script&gt;",
        "**<i>x</i>**                 | <strong>&lt;i&gt;x&lt;/i&gt;</strong>",
    })
    void inlineMarks(String markdown, String html) {
        assertEquals(html, Explanation.inline(markdown));
    }

    @Test
    void theShippedExplanationIsReadAsMeant() throws IOException {
        String html = Explanation.html(Files.readString(Path.of("data", "explanation.md")));
        assertTrue(html.startsWith("<h3>Neville&#39;s algorithm: blend lines, then blend the blends</h3>\n"), html);
        assertTrue(html.contains("<pre><code>P_01(t) = P_0 + s (P_1 - P_0),   s = (t - t_0) / (t_1 - t_0)</code></pre>"), html);
        assertTrue(html.contains("<li>two points: lerp between them</li>"), html);
        assertTrue(html.contains("f(i, t, j) = lerp(f(i, t, j-1), f(i+1, t, j), (t - t_i) / (t_j - t_i))"), html);
        assertFalse(html.contains("<em>"), "no formula's underscores became emphasis: " + html);
    }
}
