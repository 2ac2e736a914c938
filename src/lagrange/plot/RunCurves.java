package lagrange.plot;

import java.util.Arrays;
import lagrange.Neville;
import lagrange.Neville.Method;

/**
 * The intermediate polynomials of Neville's pyramid as curves: for level j, the polynomial
 * through each run of constraints i..i+j, sampled at every pixel column. A level is sampled when
 * it is first asked for after an edit and kept until the next, so moving the probe or coming
 * back to a level costs nothing, and a run whose constraints did not change (all but the runs
 * through a dragged point) is not sampled again; the arrays are reused, so sampling allocates nothing.
 */
final class RunCurves {

    private final Constraints constraints;
    private final double[] columns;
    /** samples[j][i][x]: the polynomial through constraints i..i+j at column x. */
    private final double[][][] samples = new double[Constraints.MAX][Constraints.MAX][];
    /** runTs[j][i], runYs[j][i]: the constraints run i..i+j was last sampled through. */
    private final double[][][] runTs = new double[Constraints.MAX][Constraints.MAX][];
    private final double[][][] runYs = new double[Constraints.MAX][Constraints.MAX][];
    /** Whether run i..i+j's samples were completed through runTs, runYs (not when sampling threw). */
    private final boolean[][] complete = new boolean[Constraints.MAX][Constraints.MAX];
    /** The constraints' edit count each level was sampled at; -1 when never. */
    private final int[] sampledAt = new int[Constraints.MAX];
    /** How many levels were sampled: tests check that a frame without an edit samples none. */
    int samplings;
    /** How many runs were sampled: tests check that a drag samples only the runs through the point. */
    int runSamplings;

    RunCurves(Constraints constraints, double[] columns) {
        this.constraints = constraints;
        this.columns = columns;
        Arrays.fill(sampledAt, -1);
    }

    /**
     * The run i..i+j's polynomial at every column: the model's own array, valid until the next
     * edit; read it, do not keep or change it. The constraints in use must have distinct t.
     */
    double[] curve(int j, int i) {
        if (sampledAt[j] != constraints.edits()) {
            sample(j);
        }
        return samples[j][i];
    }

    private void sample(int j) {
        samplings++;
        double[] ts = constraints.usedTs();
        double[] ys = constraints.usedYs();
        for (int i = 0; i + j < ts.length; i++) {
            if (samples[j][i] == null) {
                samples[j][i] = new double[columns.length];
                runTs[j][i] = new double[j + 1];
                runYs[j][i] = new double[j + 1];
            } else if (complete[j][i] && Arrays.equals(ts, i, i + j + 1, runTs[j][i], 0, j + 1)
                    && Arrays.equals(ys, i, i + j + 1, runYs[j][i], 0, j + 1)) {
                // dragging one point changes only the runs through it: the others are kept
                continue;
            }
            complete[j][i] = false;
            System.arraycopy(ts, i, runTs[j][i], 0, j + 1);
            System.arraycopy(ys, i, runYs[j][i], 0, j + 1);
            runSamplings++;
            Neville.sample(Method.ITERATIVE, runTs[j][i], runYs[j][i], columns, samples[j][i]);
            complete[j][i] = true;
        }
        sampledAt[j] = constraints.edits();
    }
}
