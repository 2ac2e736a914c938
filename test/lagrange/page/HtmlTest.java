package lagrange.page;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.jsoup.Jsoup;
import org.junit.jupiter.api.Test;

/** Every character HTML gives a meaning or changes, as a character reference; every other as it is. */
class HtmlTest {

    @Test
    void escapesTheFiveCharactersHtmlReads() {
        assertEquals("&lt;b&gt;Eve &amp; &quot;Mallory&quot;&lt;/b&gt; &#39;x&#39;", Html.escape("<b>Eve & \"Mallory\"</b> 'x'"));
    }

    @Test
    void leavesEveryOtherCharacterAsItIs() {
        String text = "Zoë Ångström: P(t) = (t1 - t)/(t1 - t0) P0, t* = 300 \u2013 \uD83D\uDE00\n";
        assertEquals(text, Html.escape(text));
        assertEquals("", Html.escape(""));
    }

    @Test
    void keepsACarriageReturnAsWritten() {
        String text = "Mallory\rt\r\n";
        assertEquals("Mallory&#13;t&#13;\n", Html.escape(text));
        assertEquals(text, Jsoup.parse("<h1>" + Html.escape(text) + "</h1>").selectFirst("h1").wholeText(),
                "a raw CR would reach the page as LF or not at all");
    }

    @Test
    void escapesAnAmpersandOnlyOnce() {
        assertEquals("&amp;amp;", Html.escape("&amp;"), "a reference typed in a file shows as typed");
    }
}
