package lagrange.curve;

import java.util.List;
import java.util.function.UnaryOperator;

/**
 * While a clicked point is dragged, only the part of a subdivision curve that the point reaches
 * is refined again: the lecture's "local control", put to work. Both of
 * {@link lagrange.Subdivision}'s schemes make each new point from the four neighbours of its
 * edge, 1.5 edges of the round's spacing to either side, and that spacing halves each round:
 *
 * <ul>
 *   <li>clicked point i reaches only the curve strictly between points i - {@link #REACH} and
 *       i + REACH (1.5 + 0.75 + ... edges: less than 3);
 *   <li>a refinement of only some of the points takes their first and last as the curve's
 *       ends, which disturbs the curve less than {@link #MARGIN} edges inward (half an edge in
 *       the first round, 1.5 times the round's spacing in each next: 0.5 + 0.75 + ... is less
 *       than 2).
 * </ul>
 *
 * So refining points i - 5 to i + 5 gives the curve from i - 3 to i + 3 to the bit, with the
 * very operations of a whole refinement: 10 edges of work instead of 29 for 30 points. The
 * Catmull-Rom curve ({@link lagrange.CatmullRom}) reaches less: each segment is made of its edge's
 * four neighbours alone (point i moves only the curve between points i - 2 and i + 2), and a
 * part's phantom ends bend only its first and last segment; the same bounds hold for it.
 */
final class LocalRefinement {

    /** Clicked point i moves the curve strictly between points i - REACH and i + REACH. */
    static final int REACH = 3;
    /** A part's own ends disturb its curve less than this many edges inward. */
    static final int MARGIN = 2;

    private LocalRefinement() {
    }

    /**
     * Brings {@code curve}, the refinement of {@code points} before point {@code moved} moved,
     * up to date: refines the points from moved - REACH - MARGIN to moved + REACH + MARGIN with
     * {@code refine} and copies the part from point moved - REACH to moved + REACH into
     * {@code curve}, in place. Returns false and changes nothing where that cannot give the
     * whole refinement: {@code curve} has not (m - 1) 2^levels + 1 points for the m points (two
     * were merged, or there are fewer than two), or the moved point now lies on a neighbour
     * (they would merge). Cost O(2^levels).
     */
    static boolean update(double[][] curve, List<double[]> points, int moved, int levels,
            UnaryOperator<double[][]> refine) {
        int m = points.size();
        int spacing = 1 << levels;
        if (m < 2 || curve.length != (m - 1) * spacing + 1) {
            return false;
        }
        int first = Math.max(0, moved - REACH - MARGIN);
        int last = Math.min(m - 1, moved + REACH + MARGIN);
        for (int i = Math.max(first, moved - 1); i < Math.min(last, moved + 1); i++) {
            if (samePlace(points.get(i), points.get(i + 1))) {
                return false;
            }
        }
        double[][] part = points.subList(first, last + 1).toArray(double[][]::new);
        double[][] refined = refine.apply(part);
        int from = Math.max(0, moved - REACH) * spacing;
        int to = Math.min(m - 1, moved + REACH) * spacing;
        System.arraycopy(refined, from - first * spacing, curve, from, to - from + 1);
        return true;
    }

    /** As the refinement merges them: coordinates compared with ==. */
    private static boolean samePlace(double[] a, double[] b) {
        return a[0] == b[0] && a[1] == b[1];
    }
}
