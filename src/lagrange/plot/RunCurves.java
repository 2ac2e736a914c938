package lagrange.plot;

import java.util.Arrays;
import lagrange.Neville;
import lagrange.Neville.Method;

/**
 * The intermediate polynomials of Neville's pyramid as curves: for level j, the polynomial
 * through each run of constraints i..i+j, sampled at every pixel column. A level is sampled when
 * it is first asked for after an edit and kept until the next, so moving the probe or coming
 * back to a level costs nothing; the arrays are reused, so sampling allocates nothing per sample.
 */
final class RunCurves {

    private final Constraints constraints;
    private final double[] columns;
    /** samples[j][i][x]: the polynomial through constraints i..i+j at column x. */
    private final double[][][] samples = new double[Constraints.MAX][Constraints.MAX][];
    /** The constraints' edit count each level was sampled at; -1 when never. */
    private final int[] sampledAt = new int[Constraints.MAX];
    /** How many levels were sampled: tests check that a frame without an edit samples none. */
    int samplings;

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
            }
            Neville.sample(Method.ITERATIVE, Arrays.copyOfRange(ts, i, i + j + 1),
                    Arrays.copyOfRange(ys, i, i + j + 1), columns, samples[j][i]);
        }
        sampledAt[j] = constraints.edits();
    }
}
