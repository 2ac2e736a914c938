package lagrange.page;

import java.util.List;
import java.util.Map;
import java.util.regex.Pattern;

/**
 * The page's HTML, from what was found: the author, the face, the snapshots, the source, the
 * jar and the explanation, in the lecture's order (who, then the pictures the program made, part
 * by part as the lecture's deliverables are, its source and the typed explanation). Every text from a file is escaped here; file names are the
 * page's own or match the snapshots' pattern. No script and no link out of the folder (but the
 * author's mailto).
 */
final class PageHtml {

    /** The mark by which the page knows an index.html as one it wrote, which it may replace. */
    static final String GENERATOR = "<meta name=\"generator\" content=\"Lagrange-Neville sketch: project page\">";
    /** An address a mailto link can carry as it is; anything else is shown as text only. */
    private static final Pattern ADDRESS = Pattern.compile("[^\\s@<>\"'?#&%]+@[^\\s@<>\"'?#&%]+");

    /**
     * What the page shows.
     *
     * @param author the title, name and email
     * @param face the face picture's size when it was copied beside the page, else null
     * @param faceProblem why there is no face picture, "" when there is one
     * @param placeholders what is still the shipped placeholder ({@link Placeholders}), one sentence each
     * @param snapshots the snapshots, newest first
     * @param sourceFiles how many files source.zip holds, 0 when there is none
     * @param listing whether source.html, the printable listing, was written
     * @param jar whether lagrange-neville.jar lies beside the page
     * @param explanation the typed explanation's Markdown, null when there is none
     * @param applet whether the sketch for a browser was copied beside the page ({@link AppletCopy})
     * @param live each snapshot's address in that copy, by name: its state opened there
     */
    record Content(PageAuthor author, ImageSize face, String faceProblem, List<String> placeholders,
            List<SnapshotList.Entry> snapshots, int sourceFiles, boolean listing, boolean jar, String explanation,
            boolean applet, Map<String, String> live) {
    }

    private PageHtml() {
    }

    static String html(Content page) {
        StringBuilder out = new StringBuilder();
        head(out, page.author());
        header(out, page);
        out.append("<main>\n");
        pictures(out, page.snapshots(), page.live());
        program(out, page.sourceFiles(), page.listing(), page.jar());
        out.append("<section id=\"explanation\">\n<h2>How Neville's algorithm works</h2>\n")
                .append(page.explanation() != null ? Explanation.html(page.explanation())
                        : "<p class=\"problem\">No explanation yet: write it in data/" + ProjectPage.EXPLANATION
                                + " and write this page again.</p>\n")
                .append("</section>\n</main>\n<footer>\n<p>Written by the sketch: key w in its window, or <code>")
                .append(ProjectPage.ARGUMENT).append("</code> on its command line.</p>\n</footer>\n</body>\n</html>\n");
        return out.toString();
    }

    private static void head(StringBuilder out, PageAuthor author) {
        out.append("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n")
                .append("<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n")
                .append(GENERATOR).append('\n')
                .append("<title>").append(Html.escape(author.title())).append(" \u2013 ")
                .append(Html.escape(author.name())).append("</title>\n")
                .append("<style>\n").append(PageStyle.CSS).append("</style>\n</head>\n<body>\n");
    }

    /** The title, the name, the face and the email, and what is wrong with author.json or pic.jpg. */
    private static void header(StringBuilder out, Content page) {
        PageAuthor author = page.author();
        String name = Html.escape(author.name());
        out.append("<header>\n");
        if (page.face() != null) {
            out.append("<img class=\"face\" src=\"").append(ProjectPage.FACE).append("\" alt=\"The face of ")
                    .append(name).append("\" ").append(page.face().attributes()).append(">\n");
        }
        out.append("<h1>").append(Html.escape(author.title())).append("</h1>\n")
                .append("<p class=\"name\">").append(name).append("</p>\n");
        if (!author.email().isEmpty()) {
            String email = Html.escape(author.email());
            out.append("<p class=\"email\">")
                    .append(ADDRESS.matcher(author.email()).matches()
                            ? "<a href=\"mailto:" + email + "\">" + email + "</a>" : email)
                    .append("</p>\n");
        }
        problem(out, author.problem());
        problem(out, page.faceProblem());
        page.placeholders().forEach(placeholder -> problem(out, placeholder));
        if (page.applet()) { // the lecture's "URL of your applet": this folder's copy, on any web server
            out.append("<p class=\"live\"><a href=\"").append(AppletCopy.PAGE).append("\">Run it in your browser</a></p>\n");
        }
        out.append("</header>\n");
    }

    private static void problem(StringBuilder out, String problem) {
        if (!problem.isEmpty()) {
            out.append("<p class=\"problem\">").append(Html.escape(problem)).append("</p>\n");
        }
    }

    private static void pictures(StringBuilder out, List<SnapshotList.Entry> snapshots, Map<String, String> live) {
        out.append("<section id=\"pictures\">\n<h2>Pictures made by the program</h2>\n");
        if (snapshots.isEmpty()) {
            out.append("<p class=\"problem\">No snapshots yet: press p in the sketch's window,")
                    .append(" then w to write this page again.</p>\n");
        } else {
            out.append("<p>").append(snapshots.size()).append(snapshots.size() == 1 ? " snapshot" : " snapshots")
                    .append(", part by part, newest first in each, each snapped with p in the sketch. The JSON beside each opens it")
                    .append(" again in the sketch: press o in its window, or run <code>java -jar ")
                    .append(ProjectPage.JAR).append(' ').append(snapshots.get(0).name())
                    .append(".json</code> in this folder.</p>\n");
        }
        Deliverable.sort(snapshots).forEach((part, own) -> part(out, part, own, live));
        out.append("</section>\n");
    }

    /** A part's own section: its heading, then its snapshots, or how to snap one. */
    private static void part(StringBuilder out, Deliverable part, List<SnapshotList.Entry> snapshots,
            Map<String, String> live) {
        out.append("<section id=\"").append(part.id).append("\">\n<h3>").append(Html.escape(part.heading))
                .append("</h3>\n");
        if (snapshots.isEmpty()) {
            out.append("<p>No snapshot of the ").append(part.mode())
                    .append(" yet: TAB to it in the sketch's window, press p, then w to write this page again.</p>\n");
        }
        for (SnapshotList.Entry snapshot : snapshots) {
            figure(out, snapshot, live.getOrDefault(snapshot.name(), ""));
        }
        out.append("</section>\n");
    }

    /** One snapshot: its picture, with the caption's first line as its alt text, and the whole caption. */
    private static void figure(StringBuilder out, SnapshotList.Entry snapshot, String live) {
        String caption = Html.escape(snapshot.caption().get(0));
        out.append("<figure id=\"").append(snapshot.name()).append("\">\n")
                .append("<img").append(snapshot.svg().isEmpty() ? "" : " class=\"screen\"").append(" src=\"")
                .append(snapshot.picture()).append("\" alt=\"Snapshot ").append(snapshot.name())
                .append(": ").append(caption).append('"')
                .append(snapshot.size() == null ? "" : " " + snapshot.size().attributes()).append(">\n");
        if (!snapshot.svg().isEmpty()) { // printed sharp: the vector picture in place of the JPEG
            out.append("<img class=\"print\" src=\"").append(snapshot.svg()).append("\" alt=\"Snapshot ")
                    .append(snapshot.name()).append(": ").append(caption).append('"')
                    .append(snapshot.size() == null ? "" : " " + snapshot.size().attributes()).append(">\n");
        }
        out
                .append("<figcaption><span class=\"snapshot-name\">").append(snapshot.name()).append("</span>: ")
                .append(caption);
        for (String line : snapshot.caption().subList(1, snapshot.caption().size())) {
            out.append("<br>\n").append(Html.escape(line));
        }
        if (!snapshot.json().isEmpty()) {
            out.append("<br>\n<a href=\"").append(snapshot.json()).append("\">").append(snapshot.json()).append("</a>");
        }
        if (!snapshot.svg().isEmpty()) {
            out.append("<br>\n<a href=\"").append(snapshot.svg()).append("\">").append(snapshot.svg())
                    .append("</a>: vector picture, for printing");
        }
        if (!live.isEmpty()) {
            out.append("<br>\n<a class=\"live\" href=\"").append(Html.escape(live)).append("\">open it live</a>");
        }
        out.append("</figcaption>\n</figure>\n");
    }

    private static void program(StringBuilder out, int sourceFiles, boolean listing, boolean jar) {
        String sources = ProjectPage.SOURCES;
        String program = ProjectPage.JAR;
        String printable = ProjectPage.LISTING;
        out.append("<section id=\"program\">\n<h2>The program</h2>\n<ul>\n<li>")
                .append(sourceFiles > 0
                        ? "The source code: <a href=\"" + sources + "\">" + sources + "</a>, the " + sourceFiles
                                + " files of src/."
                        : "The source code was not found: write this page from the project's folder (it has src/)"
                                + " or from the jar.")
                .append(listing
                        ? "</li>\n<li>The source to read and print: <a href=\"" + printable + "\">" + printable
                                + "</a>, Neville's algorithm and each part's own files, with line numbers."
                        : "")
                .append("</li>\n<li>")
                .append(jar
                        ? "The interactive program: <a href=\"" + program + "\">" + program + "</a>; run it with"
                                + " <code>java -jar " + program + "</code> (Java 17 or newer)."
                        : "The interactive program: put " + program + " beside this page and write it again.")
                .append("</li>\n</ul>\n</section>\n");
    }
}
