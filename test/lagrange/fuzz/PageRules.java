package lagrange.fuzz;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.util.Locale;
import java.util.Map;
import java.util.Set;
import java.util.regex.Pattern;
import org.jsoup.Jsoup;
import org.jsoup.nodes.Attribute;
import org.jsoup.nodes.Element;

/**
 * What the explanation's HTML may hold, read back by a real HTML parser (jsoup, as a browser
 * builds its tree): only the elements Markdown makes, each with only its own attributes, and
 * addresses only of the schemes the page allows. Anything else got into the page by a way round
 * its rules, whatever the text was.
 */
final class PageRules {

    /** Each element Markdown makes, with the attributes it may carry. */
    private static final Map<String, Set<String>> MARKDOWN = Map.ofEntries(
            Map.entry("p", Set.of()), Map.entry("h3", Set.of()), Map.entry("h4", Set.of()),
            Map.entry("h5", Set.of()), Map.entry("h6", Set.of()), Map.entry("blockquote", Set.of()),
            Map.entry("ul", Set.of()), Map.entry("ol", Set.of("start")), Map.entry("li", Set.of()),
            Map.entry("pre", Set.of()), Map.entry("code", Set.of("class")), Map.entry("hr", Set.of()),
            Map.entry("br", Set.of()), Map.entry("em", Set.of()), Map.entry("strong", Set.of()),
            Map.entry("a", Set.of("href", "title", "rel")), Map.entry("img", Set.of("src", "alt", "title")),
            Map.entry("table", Set.of()), Map.entry("thead", Set.of()), Map.entry("tbody", Set.of()),
            Map.entry("tr", Set.of()), Map.entry("th", Set.of("align")), Map.entry("td", Set.of("align")));
    private static final Set<String> LINK_SCHEMES = Set.of("", "http", "https", "mailto");
    private static final Pattern PICTURE_DATA = Pattern.compile("data:image/(png|jpeg|gif|webp);base64,[a-z0-9+/]*=*");
    /** A scheme as the URL standard reads it: a letter, then letters, digits, + - and . before the colon. */
    private static final Pattern SCHEME = Pattern.compile("([a-z][a-z0-9+.-]*):.*", Pattern.DOTALL);

    private PageRules() {
    }

    /** Fails, naming what and where, unless {@code html} keeps to the rules above. */
    static void explanation(String html) {
        Element body = Jsoup.parseBodyFragment(html).body();
        for (Element element : body.getAllElements()) {
            if (element == body) {
                continue;
            }
            Set<String> attributes = MARKDOWN.get(element.normalName());
            if (attributes == null) {
                fail("an element <" + element.normalName() + "> no Markdown makes: " + html);
            }
            for (Attribute attribute : element.attributes()) {
                assertTrue(attributes.contains(attribute.getKey()),
                        "an attribute " + attribute.getKey() + " on <" + element.normalName() + ">: " + html);
            }
        }
        body.select("code[class]").forEach(code -> assertTrue(code.attr("class").startsWith("language-"), html));
        body.select("a[rel]").forEach(link -> assertEquals("nofollow", link.attr("rel"), html));
        body.select("a[href]").forEach(link -> assertTrue(LINK_SCHEMES.contains(scheme(link.attr("href"))),
                "a link to " + link.attr("href") + ": " + html));
        body.select("img[src]").forEach(image -> assertTrue(isPicture(image.attr("src")),
                "a picture from " + image.attr("src") + ": " + html));
    }

    /** Whether a browser shows {@code src} from beside the page, or from inside the text, and loads nothing. */
    static boolean isPicture(String src) {
        String address = browsers(src);
        String scheme = scheme(src);
        return scheme.isEmpty() ? !address.replace('\\', '/').startsWith("//")
                : scheme.equals("data") && PICTURE_DATA.matcher(address).matches();
    }

    /**
     * The scheme a browser finds in an attribute's address (lower case, "" for a relative one):
     * after stripping leading and trailing controls and spaces and removing tabs and line breaks,
     * as the URL standard does before it reads a scheme.
     */
    static String scheme(String address) {
        var scheme = SCHEME.matcher(browsers(address));
        return scheme.matches() ? scheme.group(1) : "";
    }

    private static String browsers(String address) {
        return address.replaceAll("[\\t\\n\\r]", "").replaceAll("^[\\x00-\\x20]+|[\\x00-\\x20]+$", "")
                .toLowerCase(Locale.ROOT);
    }
}
