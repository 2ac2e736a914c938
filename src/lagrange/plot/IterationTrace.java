package lagrange.plot;

import java.util.List;
import lagrange.Neville;

/**
 * The lecture's iterative form run at one t*, with the array F kept after each round j: F
 * starts as a copy of the values, and round j overwrites F[n-1] down to F[j] with the blend of
 * F[i-1] and F[i] with weight (t* - T[i-j]) / (T[i] - T[i-j]) ({@link Neville#lerp}, the blend
 * {@link Neville#iterative} makes). After round j, F[i] is the polynomial through constraints
 * i-j..i for i >= j, and F[i] for i < j is the one through 0..i, left from round i: F walks the
 * pyramid's left edge up to level j, then along level j, and after the last round it holds the
 * whole left edge, whose top F[n-1] is P(t*). Cost O(n^2), once, when made.
 */
public final class IterationTrace {

    /** The lecture's code, as the slide shows it, with its parentheses balanced. */
    public static final List<String> CODE = List.of(
            "float f(float Y[], float[] T, float t) {",
            "  float F[] = Y.clone();",
            "  for (int j = 1; j < n; j++)",
            "    for (int i = n-1; i >= j; i--)",
            "      F[i] = ((t-T[i-j])*F[i] - (t-T[i])*F[i-1]) / (T[i]-T[i-j]);",
            "  return F[n-1];",
            "}");

    private final double t;
    /** rounds[j]: F after round j; rounds[0] is the copy of the values. */
    private final double[][] rounds;

    /**
     * Runs the update through the constraints (ts[i], ys[i]) at t.
     *
     * @throws IllegalArgumentException as {@link Neville#iterative}
     */
    IterationTrace(double[] ts, double[] ys, double t) {
        Neville.iterative(ts, ys, t); // checks the input, by the core's own rules
        this.t = t;
        int n = ts.length;
        rounds = new double[n][];
        double[] f = ys.clone();
        rounds[0] = f.clone();
        for (int j = 1; j < n; j++) {
            for (int i = n - 1; i >= j; i--) {
                f[i] = Neville.lerp(t, ts[i - j], f[i - 1], ts[i], f[i]);
            }
            rounds[j] = f.clone();
        }
    }

    /** F after round j, a copy; round 0 is the values themselves. */
    public double[] afterRound(int j) {
        return rounds[j].clone();
    }

    /** How many constraints: rounds 0..n-1. */
    public int n() {
        return rounds.length;
    }

    /** F[n-1] after the last round: P(t*). */
    public double value() {
        double[] last = rounds[rounds.length - 1];
        return last[last.length - 1];
    }

    /** The panel's computed lines, below the code: F after each round, then P(t*). */
    public List<String> lines() {
        List<String> lines = new java.util.ArrayList<>();
        lines.add("at t* = " + ShortNumbers.decimal(t) + ", F after round j (F[i], i >= j: the polynomial through i-j..i):");
        for (int j = 0; j < rounds.length; j++) {
            StringBuilder row = new StringBuilder(j == 0 ? "j = 0 (Y):" : "j = " + j + ":");
            for (double v : rounds[j]) {
                row.append("  ").append(ShortNumbers.decimal(v));
            }
            lines.add(row.toString());
        }
        lines.add("F[" + (rounds.length - 1) + "] = " + ShortNumbers.decimal(value()) + " = P(t*)");
        return lines;
    }
}
