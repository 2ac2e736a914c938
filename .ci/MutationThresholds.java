import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;
import java.util.TreeMap;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * Fails (exit 1) when any mutated class has fewer than MIN percent of its mutants killed, and
 * prints each class's score. PIT checks only the overall score; this checks every class.
 * Usage: java .ci/MutationThresholds.java target/pit-reports/mutations.xml 80
 */
public class MutationThresholds {
    public static void main(String[] args) throws Exception {
        String xml = Files.readString(Path.of(args[0]));
        int min = Integer.parseInt(args[1]);
        Pattern mutation = Pattern.compile(
                "<mutation detected='(true|false)'[^>]*>.*?<mutatedClass>([^<$]+)[^<]*</mutatedClass>", Pattern.DOTALL);
        Map<String, int[]> byClass = new TreeMap<>();
        Matcher m = mutation.matcher(xml);
        while (m.find()) {
            int[] counts = byClass.computeIfAbsent(m.group(2), c -> new int[2]);
            counts[0] += m.group(1).equals("true") ? 1 : 0;
            counts[1]++;
        }
        if (byClass.isEmpty()) {
            System.err.println("no mutations in " + args[0]);
            System.exit(1);
        }
        boolean ok = true;
        for (Map.Entry<String, int[]> e : byClass.entrySet()) {
            int killed = e.getValue()[0];
            int total = e.getValue()[1];
            boolean below = killed * 100 < min * total;
            ok &= !below;
            if (below || System.getenv("MUTATION_VERBOSE") != null) {
                System.out.printf("%s %s: %d of %d killed (%d%%)%n", below ? "BELOW " + min + "%" : "ok", e.getKey(),
                        killed, total, killed * 100 / total);
            }
        }
        System.exit(ok ? 0 : 1);
    }
}
