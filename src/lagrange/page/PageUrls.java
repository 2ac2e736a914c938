package lagrange.page;

import java.util.Locale;
import java.util.Set;
import java.util.regex.Pattern;
import org.commonmark.renderer.html.UrlSanitizer;

/**
 * The addresses the explanation's links and images may have on the page; any other becomes "",
 * a link or image that goes nowhere. A link may lead to a file beside the page (a relative
 * address), to the web or to an email: {@code http}, {@code https}, {@code mailto}. An image
 * must lie beside the page (a relative address, as the page is copied whole to a server) or be
 * inside the text as a {@code data:image/...} address: the page loads nothing from the network.
 * A scheme is read as a browser reads it, so that {@code JavaScript:}, {@code " javascript:"} and
 * {@code "java\tscript:"} are all {@code javascript:}, never allowed.
 */
final class PageUrls implements UrlSanitizer {

    private static final Set<String> LINK_SCHEMES = Set.of("", "http", "https", "mailto");
    /** A picture's bytes in the address: the formats a browser shows, in base64. */
    private static final Pattern PICTURE_DATA =
            Pattern.compile("data:image/(?:png|jpeg|gif|webp);base64,[A-Za-z0-9+/]*={0,2}", Pattern.CASE_INSENSITIVE);

    @Override
    public String sanitizeLinkUrl(String url) {
        return LINK_SCHEMES.contains(scheme(url)) ? url : "";
    }

    @Override
    public String sanitizeImageUrl(String url) {
        String scheme = scheme(url);
        // a browser reads \ as / in a web address, and //host (or /\host) is another server
        boolean besideThePage = scheme.isEmpty() && !asBrowserReads(url).replace('\\', '/').startsWith("//");
        return besideThePage || scheme.equals("data") && PICTURE_DATA.matcher(asBrowserReads(url)).matches() ? url : "";
    }

    /**
     * The address's scheme in lower case, "" for a relative address: what comes before the first
     * {@code :} when no {@code / ? #} comes before it (the WHATWG URL standard's reading).
     */
    static String scheme(String url) {
        String address = asBrowserReads(url);
        for (int i = 0; i < address.length(); i++) {
            char c = address.charAt(i);
            if (c == ':') {
                return address.substring(0, i).toLowerCase(Locale.ROOT);
            }
            if (c == '/' || c == '?' || c == '#' || c == '\\') {
                return "";
            }
        }
        return "";
    }

    /**
     * The address as a browser's URL parser starts on it: leading and trailing controls and
     * spaces stripped, every tab and line break inside removed.
     */
    static String asBrowserReads(String url) {
        StringBuilder kept = new StringBuilder(url.length());
        for (int i = 0; i < url.length(); i++) {
            char c = url.charAt(i);
            if (c != '\t' && c != '\n' && c != '\r') {
                kept.append(c);
            }
        }
        int start = 0;
        int end = kept.length();
        while (start < end && kept.charAt(start) <= ' ') {
            start++;
        }
        while (end > start && kept.charAt(end - 1) <= ' ') {
            end--;
        }
        return kept.substring(start, end);
    }
}
