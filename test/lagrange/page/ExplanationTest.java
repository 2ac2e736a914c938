package lagrange.page;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.jsoup.Jsoup;
import org.jsoup.nodes.Element;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/** The typed explanation as CommonMark with tables: what a student writes, and nothing typed as HTML. */
class ExplanationTest {

    @Test
    void aLinkATableAndAScriptGiveTheLinkAndTheTableAsElementsAndTheScriptAsText() {
        String html = Explanation.html("See [the lecture](https://example.org/neville.pdf).\n\n"
                + "| n | blends |\n| -: | :- |\n| 4 | 6 |\n\n<script>alert('x')</script>\n");
        Element body = Jsoup.parseBodyFragment(html).body();
        Element link = body.selectFirst("a");
        assertEquals("https://example.org/neville.pdf", link.attr("href"), html);
        assertEquals("the lecture", link.text());
        assertEquals(1, body.select("table").size(), html);
        assertEquals("n blends", body.select("table thead tr").text());
        assertEquals("4 6", body.select("table tbody tr").text());
        assertEquals("right", body.selectFirst("td").attr("align"), "the delimiter row's colons align: " + html);
        assertTrue(body.select("script").isEmpty(), html);
        assertEquals("<script>alert('x')</script>", body.child(body.childrenSize() - 1).text(), html);
    }

    @Test
    void paragraphsListsNestedListsAndCode() {
        assertEquals("<p>one\ntwo</p>\n<p>three</p>\n", Explanation.html("one\n  two\n\n\nthree\n"));
        assertEquals("", Explanation.html("\n  \n"));
        assertEquals("<ul>\n<li>a\n<ol>\n<li>b</li>\n</ol>\n</li>\n<li>c</li>\n</ul>\n",
                Explanation.html("- a\n  1. b\n- c\n"));
        assertEquals("<pre><code class=\"language-java\">if (a &lt; b &amp;&amp; **c**)\n</code></pre>\n",
                Explanation.html("```java\nif (a < b && **c**)\n```\n"));
        assertEquals("<blockquote>\n<p>q</p>\n</blockquote>\n", Explanation.html("> q"));
    }

    @Test
    void headingsStartBelowThePagesOwn() {
        assertEquals("<h3>A</h3>\n<h4>B</h4>\n<h5>C <em>c</em></h5>\n<h6>D</h6>\n<h6>E</h6>\n<h6>F</h6>\n<p>#G</p>\n",
                Explanation.html("# A\n## B ##\n### C _c_\n#### D\n##### E\n###### F\n\n#G"));
        assertEquals("<p>x</p>\n<h3>T</h3>\n<p>y</p>\n", Explanation.html("x\n# T\ny"), "a heading ends a paragraph");
        assertEquals("<h3>U</h3>\n", Explanation.html("U\n==="), "an underlined heading is a # heading");
        assertEquals("<ul>\n<li>\n<h3>H</h3>\n</li>\n<li>b</li>\n</ul>\n", Explanation.html("- # H\n- b"),
                "a heading in an item on its own line, as CommonMark writes every block");
    }

    @ParameterizedTest
    @CsvSource(delimiter = '|', quoteCharacter = '"', value = {
        "`P(t)` and `a<b`             | <p><code>P(t)</code> and <code>a&lt;b</code></p>",
        "**strong** and _em_          | <p><strong>strong</strong> and <em>em</em></p>",
        "s * P1 + (1 - s) * P0        | <p>s * P1 + (1 - s) * P0</p>",
        "t_i and t_{i+1} and P_0      | <p>t_i and t_{i+1} and P_0</p>",
        "<script>alert(1)</script>    | <p>&lt;script&gt;alert(1)&lt;/script&gt;</p>",
        "**<i>x</i>**                 | <p><strong>&lt;i&gt;x&lt;/i&gt;</strong></p>",
        "<b onclick=x>Eve & Mallory</b> | <p>&lt;b onclick=x&gt;Eve &amp; Mallory&lt;/b&gt;</p>",
        "[mail](mailto:a@b.org)       | <p><a rel=\"nofollow\" href=\"mailto:a@b.org\">mail</a></p>",
        "[x](javascript:alert(1))     | <p><a rel=\"nofollow\" href=\"\">x</a></p>",
        "![hand](hand.jpg \"drawn\")  | <p><img src=\"hand.jpg\" alt=\"hand\" title=\"drawn\" /></p>",
        "![far](https://x.org/a.png)  | <p><img src=\"\" alt=\"far\" /></p>",
        "<https://x.org>              | <p><a rel=\"nofollow\" href=\"https://x.org\">https://x.org</a></p>",
    })
    void inlineMarksLinksAndImages(String markdown, String html) {
        assertEquals(html + "\n", Explanation.html(markdown));
    }

    @Test
    void aTableOfTooManyCellsIsShownAsTypedWithWhy() {
        // every row is padded to the header's 100 columns: 2 characters a row ask for 100 cells
        String header = "a|".repeat(100) + "\n" + "-|".repeat(100) + "\n";
        String fits = header + "<b>\n".repeat(99);
        Element table = Jsoup.parseBodyFragment(Explanation.html(fits)).body().child(0);
        assertEquals("table", table.tagName(), "the header's 100 cells and 99 rows of 100: 10,000");
        assertEquals(Explanation.MOST_TABLE_CELLS, table.select("th, td").size());
        String html = Explanation.html(fits + "<b>\n");
        assertEquals("<p class=\"problem\">" + Explanation.tooLarge() + "</p>\n<pre><code>"
                + Html.escape(fits + "<b>\n") + "</code></pre>\n", html);
        assertTrue(Explanation.tooLarge().startsWith("A table here would have more than 10,000 cells"));
    }

    @Test
    void theShippedExplanationIsReadAsMeant() throws IOException {
        String html = Explanation.html(Files.readString(Path.of("data", "explanation.md")));
        assertTrue(html.startsWith("<h3>Neville's algorithm: blend lines, then blend the blends</h3>\n"), html);
        assertTrue(html.contains("<pre><code>P_01(t) = P_0 + s (P_1 - P_0),   s = (t - t_0) / (t_1 - t_0)\n</code></pre>"), html);
        assertTrue(html.contains("<li>two points: lerp between them</li>"), html);
        assertTrue(html.contains("f(i, t, j) = lerp(f(i, t, j-1), f(i+1, t, j), (t - t_i) / (t_j - t_i))"), html);
        assertFalse(html.contains("<em>"), "no formula's underscores became emphasis: " + html);
    }
}
