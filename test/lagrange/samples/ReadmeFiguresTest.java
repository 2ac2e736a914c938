package lagrange.samples;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import lagrange.Neville;
import lagrange.Nodes;
import lagrange.mode.Area;
import org.junit.jupiter.api.Test;

/**
 * The figures README.md quotes for the samples mode are the ones the program computes (issue 27,
 * item 17): each is found in the README by its sentence and compared with the mode's own figure,
 * written as the status line writes it. A change to the mode or to the README that parts them fails
 * here, naming the sentence.
 */
class ReadmeFiguresTest {

    /** The README with its line breaks as spaces, so that a sentence wrapped anywhere is found. */
    private static final String README = readme();
    /**
     * An error drawn at the error panel's bottom: round-off of values near 1 (a few units of 2.2e-16),
     * within one decade of the panel's lowest value, 1e-16, so within a few pixels of its edge.
     */
    private static final double BOTTOM = 10 * SamplesFrame.SMALLEST_ERROR;

    private static String readme() {
        try {
            return Files.readString(Path.of("README.md"), StandardCharsets.UTF_8).replaceAll("\\s*\\n\\s*", " ");
        } catch (IOException unreadable) {
            throw new AssertionError(unreadable);
        }
    }

    private static FunctionSamples mode(NodeSet nodes, int n) {
        FunctionSamples mode = new FunctionSamples(new Area(10, 122, 590, 524));
        assertEquals("", mode.restore(new SamplesState(SampledFunction.RUNGE, nodes, n, Neville.Method.ITERATIVE, List.of())));
        return mode;
    }

    private static String error(NodeSet nodes, int n) {
        return FunctionSamples.figure(mode(nodes, n).polynomial().maxError());
    }

    private static String lebesgue(NodeSet nodes, int n) {
        return FunctionSamples.figure(mode(nodes, n).polynomial().lebesgue());
    }

    /** The groups of the README's one match of {@code sentence}; fails when the sentence is gone. */
    private static String[] quoted(String sentence) {
        Matcher m = Pattern.compile(sentence).matcher(README);
        assertTrue(m.find(), "README.md no longer says: " + sentence);
        String[] groups = new String[m.groupCount()];
        Arrays.setAll(groups, g -> m.group(g + 1));
        return groups;
    }

    @Test
    void theStatusLineQuotedIsTheModesOwn() {
        assertEquals(mode(NodeSet.EQUISPACED, 11).status(), quoted("for example \"(Runge, 11 equispaced nodes: [^\"]+)\"")[0]);
    }

    @Test
    void rungesSwingAndChebyshevsNodesInFigures() {
        String[] swing = quoted("\\(21 nodes: max error ([0-9.]+) over the plotted columns, ([0-9.]+) at its peak");
        assertEquals(error(NodeSet.EQUISPACED, 21), swing[0], "what the window says at 21 equispaced nodes");
        double[] ts = Nodes.equispaced(21, -1, 1);
        double[] fine = new double[10_001];
        Arrays.setAll(fine, k -> -1 + 2.0 * k / (fine.length - 1));
        assertEquals(FunctionSamples.figure(RungeFiguresTest.maxError(ts, fine)), swing[1], "the peak, on a grid 19 times finer");
        String[] chebyshev = quoted("max error ([0-9.]+) at 11 nodes, ([0-9.]+) at 21; Lebesgue ([0-9.]+) instead of ([0-9.]+)\\)");
        assertEquals(List.of(error(NodeSet.CHEBYSHEV, 11), error(NodeSet.CHEBYSHEV, 21), lebesgue(NodeSet.CHEBYSHEV, 11),
                lebesgue(NodeSet.EQUISPACED, 11)), List.of(chebyshev));
        assertEquals(error(NodeSet.EQUISPACED, 11), quoted("`8-runge-11-equispaced.json` \\| [^|]*max error ([0-9.]+)")[0]);
        assertEquals(error(NodeSet.CHEBYSHEV, 11), quoted("`9-runge-11-chebyshev.json` \\| [^|]*max error ([0-9.]+)")[0]);
    }

    @Test
    void theErrorReachesTheBottomOnlyWhereANodeFallsOnAColumn() {
        String[] said = quoted("one of the ([0-9]+) plotted columns: at every node of the default ([0-9]+) equispaced ones,"
                + " at ([0-9]+) of ([0-9]+) equispaced nodes, and at only the middle one of ([0-9]+) Chebyshev nodes");
        assertEquals(mode(NodeSet.EQUISPACED, 11).columns().length, Integer.parseInt(said[0]), "the columns");
        int n = Integer.parseInt(said[1]);
        assertEquals(FunctionSamples.DEFAULT_NODES, n);
        assertEquals(n, atTheBottom(mode(NodeSet.EQUISPACED, n)).size(), "every default node");
        assertEquals(Integer.parseInt(said[2]), atTheBottom(mode(NodeSet.EQUISPACED, Integer.parseInt(said[3]))).size());
        int chebyshev = Integer.parseInt(said[4]);
        assertEquals(List.of(chebyshev / 2), atTheBottom(mode(NodeSet.CHEBYSHEV, chebyshev)), "the middle node alone");
    }

    /** The nodes whose nearest plotted column has its error at the panel's bottom. */
    private static List<Integer> atTheBottom(FunctionSamples mode) {
        double[] columns = mode.columns();
        double[] errors = mode.polynomial().errors();
        List<Integer> nodes = new java.util.ArrayList<>();
        for (int i = 0; i < mode.n(); i++) {
            double node = mode.polynomial().node(i);
            int nearest = 0;
            for (int k = 1; k < columns.length; k++) {
                nearest = Math.abs(columns[k] - node) < Math.abs(columns[nearest] - node) ? k : nearest;
            }
            if (errors[nearest] <= BOTTOM) {
                nodes.add(i);
            }
        }
        return nodes;
    }
}
