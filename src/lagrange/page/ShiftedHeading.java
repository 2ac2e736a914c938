package lagrange.page;

import java.util.Map;
import java.util.Set;
import org.commonmark.node.Heading;
import org.commonmark.node.Node;
import org.commonmark.renderer.NodeRenderer;
import org.commonmark.renderer.html.HtmlNodeRendererContext;
import org.commonmark.renderer.html.HtmlWriter;

/**
 * The explanation's headings below the page's own: the page's title is h1 and its sections h2,
 * so the text's {@code #} is h3, {@code ##} h4, and every deeper one h6, the last HTML has.
 */
final class ShiftedHeading implements NodeRenderer {

    /** The page's own heading levels, above every heading of the text. */
    static final int PAGE_LEVELS = 2;
    /** HTML's deepest heading. */
    static final int DEEPEST = 6;

    private final HtmlNodeRendererContext context;
    private final HtmlWriter html;

    ShiftedHeading(HtmlNodeRendererContext context) {
        this.context = context;
        this.html = context.getWriter();
    }

    /** The level a heading of Markdown level {@code markdownLevel} (1 for {@code #}) takes on the page. */
    static int level(int markdownLevel) {
        return Math.min(markdownLevel + PAGE_LEVELS, DEEPEST);
    }

    @Override
    public Set<Class<? extends Node>> getNodeTypes() {
        return Set.of(Heading.class);
    }

    @Override
    public void render(Node node) {
        Heading heading = (Heading) node;
        String tag = "h" + level(heading.getLevel());
        html.line();
        html.tag(tag, context.extendAttributes(heading, tag, Map.of()));
        Node child = heading.getFirstChild();
        while (child != null) {
            Node next = child.getNext(); // rendering may not move a node, but read the next one first as CommonMark does
            context.render(child);
            child = next;
        }
        html.tag('/' + tag);
        html.line();
    }
}
