package lagrange.page;

import java.util.ArrayList;
import java.util.List;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * The typed explanation, data/explanation.md, as HTML: the part of Markdown a short text needs.
 * Blocks are split by blank lines: {@code #} headings (one to three), lists ({@code - } or
 * {@code * } items, or {@code 1. } items), fenced code between {@code ```} lines, and paragraphs.
 * Within a line: {@code `code`}, {@code **strong**} and {@code _emphasis_}. A single {@code *}
 * stays a star, so that formulas in plain text ({@code s * P1}) read as written. Everything else,
 * HTML included, is shown as typed. A few lines of our own rather than a Markdown library: the
 * text is one short file, and every character of it must be escaped, which these lines do in one
 * place.
 */
final class Explanation {

    private static final Pattern HEADING = Pattern.compile("(#{1,3})\\s+(.*?)\\s*#*\\s*");
    private static final Pattern BULLET = Pattern.compile("[-*]\\s+(.*)");
    private static final Pattern NUMBERED = Pattern.compile("\\d{1,9}[.)]\\s+(.*)");
    private static final Pattern CODE = Pattern.compile("`([^`]+)`");
    private static final Pattern STRONG = Pattern.compile("\\*\\*(\\S(?:.*?\\S)??)\\*\\*");
    private static final Pattern EMPHASIS = Pattern.compile("(?<![\\w])_(\\S(?:.*?\\S)??)_(?![\\w])");
    private static final String FENCE = "```";
    /** The page's own headings are h1 (the title) and h2 (its sections): the text's start at h3. */
    private static final int FIRST_LEVEL = 3;

    private Explanation() {
    }

    /** The text as HTML blocks, one per line of output. O(length). */
    static String html(String markdown) {
        List<String> lines = markdown.lines().toList();
        StringBuilder out = new StringBuilder();
        List<String> paragraph = new ArrayList<>();
        String listTag = "";
        for (int i = 0; i < lines.size(); i++) {
            String line = lines.get(i).strip();
            Matcher heading = HEADING.matcher(line);
            Matcher bullet = BULLET.matcher(line);
            Matcher numbered = NUMBERED.matcher(line);
            String itemTag = bullet.matches() ? "ul" : numbered.matches() ? "ol" : "";
            boolean continues = !line.isEmpty() && itemTag.isEmpty() && !line.startsWith(FENCE) && !heading.matches();
            if (continues) {
                paragraph.add(line); // a paragraph's next line, or the open list item's
                continue;
            }
            flush(out, paragraph, listTag);
            if (!itemTag.equals(listTag)) {
                out.append(listTag.isEmpty() ? "" : "</" + listTag + ">\n")
                        .append(itemTag.isEmpty() ? "" : "<" + itemTag + ">\n");
                listTag = itemTag;
            }
            if (!itemTag.isEmpty()) {
                paragraph.add(itemTag.equals("ul") ? bullet.group(1) : numbered.group(1));
            } else if (heading.matches()) {
                element(out, "h" + (FIRST_LEVEL - 1 + heading.group(1).length()), inline(heading.group(2)));
            } else if (line.startsWith(FENCE)) {
                i = code(lines, i + 1, out);
            }
        }
        flush(out, paragraph, listTag);
        out.append(listTag.isEmpty() ? "" : "</" + listTag + ">\n");
        return out.toString();
    }

    /** Writes the gathered lines as a list item (inside a list) or a paragraph, and forgets them. */
    private static void flush(StringBuilder out, List<String> lines, String listTag) {
        if (!lines.isEmpty()) {
            element(out, listTag.isEmpty() ? "p" : "li", inline(String.join(" ", lines)));
            lines.clear();
        }
    }

    private static void element(StringBuilder out, String tag, String html) {
        out.append('<').append(tag).append('>').append(html).append("</").append(tag).append(">\n");
    }

    /** The fenced lines from {@code first} to the closing fence as they are; returns the fence's index. */
    private static int code(List<String> lines, int first, StringBuilder out) {
        int i = first;
        List<String> code = new ArrayList<>();
        while (i < lines.size() && !lines.get(i).strip().startsWith(FENCE)) {
            code.add(Html.escape(lines.get(i).stripTrailing()));
            i++;
        }
        out.append("<pre><code>").append(String.join("\n", code)).append("</code></pre>\n");
        return i;
    }

    /** One line's text escaped, with its code spans kept as typed and its strong and emphasised words marked. */
    static String inline(String text) {
        StringBuilder out = new StringBuilder();
        Matcher code = CODE.matcher(text);
        int done = 0;
        while (code.find()) {
            out.append(marked(text.substring(done, code.start())))
                    .append("<code>").append(Html.escape(code.group(1))).append("</code>");
            done = code.end();
        }
        return out.append(marked(text.substring(done))).toString();
    }

    private static String marked(String text) {
        String escaped = Html.escape(text);
        String strong = STRONG.matcher(escaped).replaceAll("<strong>$1</strong>");
        return EMPHASIS.matcher(strong).replaceAll("<em>$1</em>");
    }
}
