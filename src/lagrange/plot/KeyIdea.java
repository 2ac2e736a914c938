package lagrange.plot;

import java.util.List;
import lagrange.Neville;

/**
 * The lecture's key idea for n = 3, with its own names: G(t) = P(t, t0, P0, t1, P1), the line
 * through the first two points; B(t) = P(t, t1, P1, t2, P2), through the last two; and their blend
 * R(t) = G(t) + f(t) (B(t) - G(t)) with f(t) = (t - t0) / (t2 - t0), which passes through all three:
 * through P1 since G and B both do, through P0 since f(t0) = 0, through P2 since f(t2) = 1. Each
 * line is {@link Neville#lerp}, the lecture's P(t, t0, P0, t1, P1). The curves are sampled at every
 * plot column once, when made; the values at a probe t* are computed when asked.
 */
public final class KeyIdea {

    private final double[] ts;
    private final double[] ys;
    private final double[] g;
    private final double[] b;
    private final double[] r;

    /**
     * The key idea through the three constraints (ts[i], ys[i]), sampled at {@code columns}.
     *
     * @throws IllegalArgumentException if there are not three constraints, or two share a t
     */
    KeyIdea(double[] ts, double[] ys, double[] columns) {
        if (ts.length != 3 || ys.length != 3) {
            throw new IllegalArgumentException("the key idea blends three points, not " + ts.length);
        }
        this.ts = ts.clone();
        this.ys = ys.clone();
        g = new double[columns.length];
        b = new double[columns.length];
        r = new double[columns.length];
        for (int x = 0; x < columns.length; x++) {
            g[x] = g(columns[x]);
            b[x] = b(columns[x]);
            r[x] = r(columns[x]);
        }
    }

    /** G(t), the line through P0 and P1. */
    public double g(double t) {
        return Neville.lerp(t, ts[0], ys[0], ts[1], ys[1]);
    }

    /** B(t), the line through P1 and P2. */
    public double b(double t) {
        return Neville.lerp(t, ts[1], ys[1], ts[2], ys[2]);
    }

    /** f(t) = (t - t0) / (t2 - t0): 0 at t0, 1 at t2. */
    public double f(double t) {
        return (t - ts[0]) / (ts[2] - ts[0]);
    }

    /** R(t) = G(t) + f(t) (B(t) - G(t)), as the slide writes it. */
    public double r(double t) {
        double atG = g(t);
        return atG + f(t) * (b(t) - atG);
    }

    /** G at every column: the model's own array; read it, do not change it. */
    public double[] curveG() {
        return g;
    }

    public double[] curveB() {
        return b;
    }

    public double[] curveR() {
        return r;
    }

    /** What is written at the probe: "f(t*) = (t* - t0)/(t2 - t0) = 1.526". */
    public String fAt(double t) {
        return "f(t*) = (t* - t0)/(t2 - t0) = " + ShortNumbers.decimal(f(t));
    }

    /** f(t*) with its numbers: "(300 - 10)/(200 - 10) = 1.526". */
    private String fWithNumbers(double t) {
        return "(" + ShortNumbers.decimal(t) + " - " + ShortNumbers.decimal(ts[0]) + ")/(" + ShortNumbers.decimal(ts[2])
                + " - " + ShortNumbers.decimal(ts[0]) + ") = " + ShortNumbers.decimal(f(t));
    }

    /**
     * The panel's lines: G, B and R named as the slide names them (lines 0, 1, 2, in their
     * curves' colours), their values at t*, and why R passes through all three points.
     */
    public List<String> lines(double t) {
        return List.of(
                "G(t) = P(t, t0, P0, t1, P1): the line through P0 and P1",
                "B(t) = P(t, t1, P1, t2, P2): the line through P1 and P2",
                "R(t) = G(t) + f(t) (B(t) - G(t)),  f(t) = (t - t0)/(t2 - t0)",
                "at t* = " + ShortNumbers.decimal(t) + ": G = " + ShortNumbers.decimal(g(t)) + ", B = "
                        + ShortNumbers.decimal(b(t)) + ", f = " + fWithNumbers(t) + ", R = "
                        + ShortNumbers.decimal(r(t)),
                "R(t0) = P0 as f(t0) = 0;  R(t2) = P2 as f(t2) = 1;  R(t1) = P1 as G(t1) = B(t1) = P1");
    }
}
