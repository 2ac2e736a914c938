import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Set;
import java.util.TreeSet;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.zip.ZipFile;

/**
 * Fails (exit 1) when the README's claims about the jar no longer hold: its size in MB (the jar's
 * bytes / 10^6, to one decimal, as the README rounds it), and what it holds, only the sketch,
 * its sources, Processing's core, commonmark-java, data/ and the browser's applet/ (no ANTLR,
 * Kotlin, JOGL, gluegen or OpenGL classes).
 * Usage: java .ci/JarFigures.java README.md target/lagrange-neville.jar
 */
public class JarFigures {
    /**
     * The jar's folders the README names: the sketch, Processing's core (and its icons and fonts),
     * commonmark-java (the explanation's Markdown), source/, data/, applet/ and the manifest.
     */
    private static final List<String> HELD = List.of("lagrange/", "processing/", "icon/", "font/", "org/commonmark/",
            "source/", "data/", "applet/", "META-INF/");
    private static final List<String> LEFT_OUT = List.of("antlr/", "kotlin/", "com/jogamp/", "jogamp/", "processing/opengl/");

    public static void main(String[] args) throws Exception {
        String readme = Files.readString(Path.of(args[0]));
        Matcher quoted = Pattern.compile("`target/lagrange-neville\\.jar` is about ([0-9]+\\.[0-9]) MB").matcher(readme);
        if (!quoted.find()) {
            fail("README.md no longer says \"`target/lagrange-neville.jar` is about N.N MB\"");
        }
        long bytes = Files.size(Path.of(args[1]));
        String measured = String.format(java.util.Locale.ROOT, "%.1f", bytes / 1e6);
        if (!measured.equals(quoted.group(1))) {
            fail("README.md says the jar is about " + quoted.group(1) + " MB; it is " + measured + " MB (" + bytes
                    + " bytes): correct the README");
        }
        Set<String> tops = new TreeSet<>();
        try (ZipFile jar = new ZipFile(args[1])) {
            jar.stream().forEach(entry -> {
                for (String out : LEFT_OUT) {
                    if (entry.getName().startsWith(out)) {
                        fail("the jar holds " + entry.getName() + ", which the README says is left out");
                    }
                }
                String name = entry.getName();
                // held: inside a named folder, or a folder on the way to one (org/ above org/commonmark/)
                if (HELD.stream().noneMatch(held -> name.startsWith(held) || held.startsWith(name))) {
                    int slash = name.indexOf('/');
                    tops.add(slash < 0 ? name : name.substring(0, slash + 1));
                }
            });
        }
        if (!tops.isEmpty()) {
            fail("the jar holds " + tops + " beside what the README names: say it there, or leave it out");
        }
        System.out.println("the jar is " + measured + " MB and holds what the README says");
    }

    private static void fail(String why) {
        System.err.println(why);
        System.exit(1);
    }
}
