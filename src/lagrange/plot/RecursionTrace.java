package lagrange.plot;

import java.util.List;
import lagrange.Neville;

/**
 * The lecture's recursive f(i,t,j) run at one t*, instrumented: every call is counted as it
 * runs, in all and by its level j - i. The value is the one {@link Neville#recursive} gives, to
 * the bit: each call blends with {@link Neville#lerp}, the lecture's P(t, t_i, a, t_j, b), which
 * is the very blend the core's recursion makes. Level k has 2^(n-1-k) calls for its n - k
 * distinct runs: the recursion computes the pyramid's n (n + 1) / 2 entries 2^n - 1 times, which
 * is why the iterative form, O(n^2), exists. Cost O(2^n), once, when made.
 */
public final class RecursionTrace {

    /** The lecture's code, as the slide shows it (P holds the values, T the parameters). */
    public static final List<String> CODE = List.of(
            "float f(int i, float t, int j) {",
            "  if (i == j) return P[i];",
            "  float s = (t - T[i]) / (T[j] - T[i]); // blending weight",
            "  return lerp(f(i,t,j-1), f(i+1,t,j), s); // linear combination",
            "}");

    private final double[] ts;
    private final double[] ys;
    private final double t;
    private final int[] callsByLevel;
    private int calls;
    private final double value;

    /**
     * Runs f(0, t, n-1) through the constraints (ts[i], ys[i]).
     *
     * @throws IllegalArgumentException as {@link Neville#recursive}
     */
    RecursionTrace(double[] ts, double[] ys, double t) {
        Neville.recursive(ts, ys, t); // checks the input, by the core's own rules
        this.ts = ts.clone();
        this.ys = ys.clone();
        this.t = t;
        callsByLevel = new int[ts.length];
        value = f(0, ts.length - 1);
    }

    /** The lecture's f(i,t,j), counting itself. */
    private double f(int i, int j) {
        calls++;
        callsByLevel[j - i]++;
        if (i == j) {
            return ys[i];
        }
        return Neville.lerp(t, ts[i], f(i, j - 1), ts[j], f(i + 1, j));
    }

    /** f(0, t*, n-1) = P(t*). */
    public double value() {
        return value;
    }

    /** How many calls of f the run made: 2^n - 1. */
    public int calls() {
        return calls;
    }

    /** How many of them were at level j - i = {@code level}: 2^(n-1-level). */
    public int callsAtLevel(int level) {
        return callsByLevel[level];
    }

    /** How many constraints the recursion ran over. */
    public int n() {
        return ts.length;
    }

    /** The panel's computed lines, below the code. */
    public List<String> lines() {
        int n = ts.length;
        StringBuilder levels = new StringBuilder("calls by level j - i:");
        for (int level = n - 1; level >= 0; level--) {
            levels.append(level == n - 1 ? " " : ", ").append(level).append(": ").append(callsByLevel[level]);
        }
        return List.of(
                "at t* = " + ShortNumbers.decimal(t) + ": f(0, t*, " + (n - 1) + ") = " + ShortNumbers.decimal(value)
                        + " after " + calls + (calls == 1 ? " call" : " calls") + " of f, counted as they ran: 2^"
                        + n + " - 1",
                levels.toString(),
                "the pyramid has " + n * (n + 1) / 2 + " entries: the recursion computes most of them again and again");
    }
}
