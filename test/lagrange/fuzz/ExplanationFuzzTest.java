package lagrange.fuzz;

import static org.junit.jupiter.api.Assertions.assertFalse;

import com.code_intelligence.jazzer.junit.FuzzTest;
import java.nio.charset.StandardCharsets;
import lagrange.page.PageEntries;
import org.junit.jupiter.api.extension.ExtendWith;

/**
 * data/explanation.md to the page's HTML, for any bytes: read as the page reads the file (UTF-8,
 * a byte that is not UTF-8 as U+FFFD), the HTML comes within the budget and holds only what
 * Markdown makes by the page's rules ({@link PageRules}). Seeds: the shipped explanation and
 * every input a fuzz run ever found (ExplanationFuzzTestInputs).
 */
@ExtendWith(QuietReplay.class)
class ExplanationFuzzTest {

    @FuzzTest
    void explanationToHtml(byte[] file) throws Exception {
        String markdown = new String(file, StandardCharsets.UTF_8);
        String html = Budget.within("the explanation's HTML", () -> PageEntries.explanationHtml(markdown));
        PageRules.explanation(html);
        // the page's own markup never comes from the text: its sections end where the page ends them
        assertFalse(html.contains("</section>"), html);
    }
}
