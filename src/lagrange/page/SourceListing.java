package lagrange.page;

import java.io.File;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;

/**
 * The lecture's "print of your source": source.html beside the page, the Neville code and each
 * part's own files ({@link Deliverable#owns}) with line numbers, one part after the other, made
 * to be read on screen and printed (black on white, each part from a new sheet, long lines
 * wrapped rather than cut). Every line is escaped as every text on the page is; the whole
 * program stays in source.zip.
 */
final class SourceListing {

    /** The mark by which the page knows a source.html as one it wrote, which it may replace. */
    static final String GENERATOR = "<meta name=\"generator\" content=\"Lagrange-Neville sketch: source listing\">";

    private static final String CSS = """
            body { font-family: system-ui, "DejaVu Sans", sans-serif; color: #1a1a1a; background: #fff;
                   max-width: 52rem; margin: 0 auto; padding: 1rem; line-height: 1.4; }
            h1 { font-size: 1.5rem; margin: 0 0 .25rem; }
            h2 { font-size: 1.25rem; margin: 2rem 0 .5rem; border-bottom: 1px solid #ccc; }
            h3 { font-size: 1rem; margin: 1.25rem 0 .25rem; font-family: ui-monospace, "DejaVu Sans Mono", monospace; }
            pre { font-family: ui-monospace, "DejaVu Sans Mono", monospace; font-size: .8rem; line-height: 1.35;
                  white-space: pre-wrap; overflow-wrap: anywhere; background: #f6f6f6; padding: .5rem; margin: 0; }
            .line-number { color: #6a6a6a; user-select: none; }
            a { color: #0645ad; }
            @media print {
              body { max-width: none; padding: 0; color: #000; }
              pre { background: none; font-size: 8pt; }
              .line-number { color: #000; }
              h2 { break-before: page; } h2, h3 { break-after: avoid; }
              nav { display: none; }
            }
            """;

    private SourceListing() {
    }

    /**
     * Writes the listing of the sources under {@code root} into {@code out}.
     *
     * @return how many files it lists, 0 when {@code root} is null or holds no part's file (then nothing is written)
     */
    static int write(Path root, PageAuthor author, OutputStream out) throws IOException {
        List<String> paths = root == null ? List.of() : paths(root);
        int listed = 0;
        StringBuilder html = new StringBuilder();
        for (Deliverable part : Deliverable.values()) {
            if (part == Deliverable.OTHER) {
                continue;
            }
            List<String> own = paths.stream().filter(part::owns).sorted(part.order()).toList();
            html.append("<section id=\"").append(part.id).append("\">\n<h2>").append(Html.escape(part.heading))
                    .append("</h2>\n");
            if (own.isEmpty()) {
                html.append("<p>No file of this part was found.</p>\n");
            }
            for (String path : own) {
                file(html, path, Files.readAllBytes(root.resolve(path)));
            }
            html.append("</section>\n");
            listed += own.size();
        }
        if (listed > 0) {
            out.write((head(author) + html + "</body>\n</html>\n").getBytes(StandardCharsets.UTF_8));
        }
        return listed;
    }

    /** True when {@code file} is a source.html this class wrote (it bears {@link #GENERATOR}). */
    static boolean isOurs(File file) throws IOException {
        return file.isFile() && new String(Files.readAllBytes(file.toPath()), StandardCharsets.UTF_8).contains(GENERATOR);
    }

    /** Every file under {@code root}, relative to it with '/' between folders, in path order. */
    private static List<String> paths(Path root) throws IOException {
        try (Stream<Path> walk = Files.walk(root)) {
            return walk.filter(Files::isRegularFile).map(p -> root.relativize(p).toString().replace('\\', '/'))
                    .sorted().toList();
        }
    }

    private static String head(PageAuthor author) {
        StringBuilder out = new StringBuilder("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n")
                .append("<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n")
                .append(GENERATOR).append('\n')
                .append("<title>Source: ").append(Html.escape(author.title())).append(" \u2013 ")
                .append(Html.escape(author.name())).append("</title>\n<style>\n").append(CSS)
                .append("</style>\n</head>\n<body>\n<header>\n<h1>").append(Html.escape(author.title()))
                .append(": the source</h1>\n<p>").append(Html.escape(author.name())).append("</p>\n")
                .append("<p>Neville's algorithm, then each part's own files, with line numbers. The whole program is")
                .append(" in <a href=\"").append(ProjectPage.SOURCES).append("\">").append(ProjectPage.SOURCES)
                .append("</a>; the project page is <a href=\"").append(ProjectPage.PAGE).append("\">")
                .append(ProjectPage.PAGE).append("</a>.</p>\n</header>\n<nav>\n<ul>\n");
        for (Deliverable part : Deliverable.values()) {
            if (part != Deliverable.OTHER) {
                out.append("<li><a href=\"#").append(part.id).append("\">").append(Html.escape(part.heading))
                        .append("</a></li>\n");
            }
        }
        return out.append("</ul>\n</nav>\n").toString();
    }

    /** One file: its path, then each line after its number, right-aligned to the widest number. */
    private static void file(StringBuilder html, String path, byte[] bytes) {
        List<String> lines = lines(new String(bytes, StandardCharsets.UTF_8));
        int width = Integer.toString(lines.size()).length();
        html.append("<h3 id=\"").append(Html.escape(path)).append("\">src/").append(Html.escape(path))
                .append("</h3>\n<pre>");
        for (int i = 0; i < lines.size(); i++) {
            html.append("<span class=\"line-number\">").append(String.format(java.util.Locale.ROOT, "%" + width + "d", i + 1))
                    .append("  </span>").append(Html.escape(lines.get(i))).append('\n');
        }
        html.append("</pre>\n");
    }

    /** The text's lines, without their ends (\n or \r\n); a last line end makes no empty line. */
    static List<String> lines(String text) {
        List<String> lines = new ArrayList<>(List.of(text.split("\r?\n", -1)));
        if (lines.size() > 1 && lines.get(lines.size() - 1).isEmpty()) {
            lines.remove(lines.size() - 1);
        }
        return lines;
    }
}
