package lagrange.page;

import java.util.List;
import org.commonmark.Extension;
import org.commonmark.ext.gfm.tables.TablesExtension;
import org.commonmark.parser.Parser;
import org.commonmark.renderer.html.HtmlRenderer;

/**
 * The typed explanation, data/explanation.md, as HTML: CommonMark, as Markdown is written
 * everywhere, with GitHub's tables. Paragraphs, headings, lists (nested too), block quotes,
 * {@code `code`} and fenced code, emphasis, links and images, tables. HTML typed in the text is
 * shown as typed (escaped, never an element), and every link and image address passes the page's
 * own rules ({@link PageUrls}); headings start at h3, below the page's own.
 *
 * <p>A table is padded to its header's columns, so a few kilobytes of text could ask for
 * millions of cells: past {@link #MOST_TABLE_CELLS} the text is shown as typed, with a line that
 * says why, in place of pages of empty cells.
 */
final class Explanation {

    /** The most cells a table may have: a 100 x 100 table, more than any page can show. */
    static final int MOST_TABLE_CELLS = 10_000;

    private static final List<Extension> EXTENSIONS =
            List.of(TablesExtension.builder().maxCells(MOST_TABLE_CELLS).build());
    private static final Parser PARSER = Parser.builder().extensions(EXTENSIONS).build();
    private static final HtmlRenderer RENDERER = HtmlRenderer.builder()
            .extensions(EXTENSIONS)
            .escapeHtml(true)
            .sanitizeUrls(true)
            .urlSanitizer(new PageUrls())
            .nodeRendererFactory(ShiftedHeading::new)
            .build();

    private Explanation() {
    }

    /**
     * The text as HTML blocks, each ending its line. Linear in the text's length for every input
     * CommonMark 0.30 and later handle in linear time (nesting is capped at 100 levels).
     */
    static String html(String markdown) {
        try {
            return RENDERER.render(PARSER.parse(markdown));
        } catch (IllegalArgumentException tooManyCells) {
            // the tables extension's only refusal: its cell count past maxCells
            return "<p class=\"problem\">" + Html.escape(tooLarge()) + "</p>\n<pre><code>" + Html.escape(markdown)
                    + "</code></pre>\n";
        }
    }

    /** Why the text is shown as typed. */
    static String tooLarge() {
        return "A table here would have more than " + String.format("%,d", MOST_TABLE_CELLS)
                + " cells (a table has as many cells in each row as in its header): the text is shown as typed.";
    }
}
