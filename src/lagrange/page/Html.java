package lagrange.page;

/**
 * Text made safe for HTML: every text the page takes from a file goes through {@link #escape},
 * so that a name such as {@code <b>Eve & "Mallory"</b>} shows as written and makes no element.
 */
final class Html {

    private Html() {
    }

    /**
     * The text with {@code & < > " '} and a carriage return as character references, fit for an
     * element's content and for a quoted attribute value alike. O(length).
     */
    static String escape(String text) {
        StringBuilder out = new StringBuilder(text.length() + 16);
        for (int i = 0; i < text.length(); i++) {
            char c = text.charAt(i);
            switch (c) {
                case '&' -> out.append("&amp;");
                case '<' -> out.append("&lt;");
                case '>' -> out.append("&gt;");
                case '"' -> out.append("&quot;");
                case '\'' -> out.append("&#39;");
                // A raw CR is turned into LF (or, by some parsers, dropped) before the page sees it;
                // a reference keeps it in the text as written.
                case '\r' -> out.append("&#13;");
                default -> out.append(c);
            }
        }
        return out.toString();
    }
}
