package lagrange.plot;

import lagrange.Neville;

/**
 * Everything the pyramid shows at the probe's t*: Neville's tableau (the value of every run's
 * polynomial), the weight s of each blend, the Lagrange weights w_i(t*) and their sum, and the
 * texts the panel writes. Computed again only when the constraints or the probe changed: O(n^2),
 * as a probe that moves needs nothing else; each text is written again only when its number
 * changed ({@link KeptTexts}), so that dragging one point writes only the entries that blend it.
 */
public final class ProbeValues {

    private final Constraints constraints;
    private final Probe probe;
    private int computedAtEdits = -1;
    private double computedAtProbe = Double.NaN;
    /** How often the values were computed: tests check that an unchanged frame computes none. */
    int computations;

    private double[][] tableau;
    private double[][] blends;
    private double[] weights;
    private double weightSum;
    private String[][] valueTexts;
    private String[][] blendTexts;
    private String[] weightTexts;
    private String[] weightFractions;
    private String[] nodeTexts;
    private final KeptTexts keptValues = new KeptTexts(ShortNumbers::decimal);
    private final KeptTexts keptBlends = new KeptTexts(ShortNumbers::fractionOrDecimal);
    private final KeptTexts keptWeights = new KeptTexts(ShortNumbers::decimal);
    private final KeptTexts keptFractions = new KeptTexts(ShortNumbers::fraction);
    private final KeptTexts keptNodes = new KeptTexts(ShortNumbers::decimal);

    ProbeValues(Constraints constraints, Probe probe) {
        this.constraints = constraints;
        this.probe = probe;
    }

    /** Brings the values up to date; the constraints in use must have distinct t. */
    ProbeValues refresh() {
        if (computedAtEdits != constraints.edits() || computedAtProbe != probe.t()) {
            compute();
        }
        return this;
    }

    private void compute() {
        computations++;
        double t = probe.t();
        double[] ts = constraints.usedTs();
        tableau = Neville.tableau(ts, constraints.usedYs(), t);
        weights = Neville.weights(ts, t);
        int n = ts.length;
        for (KeptTexts kept : new KeptTexts[] {keptWeights, keptFractions, keptNodes}) {
            kept.slots(n);
        }
        keptValues.slots(n * n); // entry (j, i) in slot j n + i
        keptBlends.slots(n * n);
        weightSum = 0;
        weightTexts = new String[n];
        weightFractions = new String[n];
        nodeTexts = new String[n];
        for (int i = 0; i < n; i++) {
            nodeTexts[i] = keptNodes.text(i, ts[i]);
            weightSum += weights[i];
            weightTexts[i] = keptWeights.text(i, weights[i]);
            weightFractions[i] = keptFractions.text(i, weights[i]);
        }
        blends = new double[n][];
        valueTexts = new String[n][];
        blendTexts = new String[n][];
        for (int j = 0; j < n; j++) {
            int entries = tableau[j].length;
            blends[j] = new double[entries];
            valueTexts[j] = new String[entries];
            blendTexts[j] = new String[entries];
            for (int i = 0; i < entries; i++) {
                // row 0 blends nothing: its entries are the constraints' values themselves
                blends[j][i] = j == 0 ? Double.NaN : (t - ts[i]) / (ts[i + j] - ts[i]);
                valueTexts[j][i] = keptValues.text(j * n + i, tableau[j][i]);
                blendTexts[j][i] = j == 0 ? "" : keptBlends.text(j * n + i, blends[j][i]);
            }
        }
        computedAtEdits = constraints.edits();
        computedAtProbe = t;
    }

    /**
     * Whether entry (j, i)'s value at t* is the one the computation before found, and so its
     * text: dragging a point changes only the entries that blend it.
     */
    public boolean valueKept(int j, int i) {
        return keptValues.kept(j * n() + i);
    }

    /** Whether entry (j, i)'s blend weight s (j >= 1) is the one before: t*, t_i and t_{i+j} stayed. */
    public boolean blendKept(int j, int i) {
        return keptBlends.kept(j * n() + i);
    }

    /** Whether constraint i's t is the one before. */
    public boolean nodeKept(int i) {
        return keptNodes.kept(i);
    }

    /** Whether every Lagrange weight at t*, and so its text and fraction and their sum, is the one before. */
    public boolean weightsKept() {
        return keptWeights.allKept(n()) && keptFractions.allKept(n());
    }

    /** How many texts the last computation wrote afresh, of its values, blends, weights and nodes. */
    int textsWritten() {
        return keptValues.written() + keptBlends.written() + keptWeights.written() + keptFractions.written()
                + keptNodes.written();
    }

    /** The t* these values are at. */
    public double t() {
        return computedAtProbe;
    }

    /** How many constraints the pyramid blends: its bottom row's length. */
    public int n() {
        return tableau.length;
    }

    /** The value at t* of the polynomial through constraints i..i+j (Goldman's P_{i..i+j}(t*)). */
    public double value(int j, int i) {
        return tableau[j][i];
    }

    /** The whole tableau at t*, a copy, rows as {@link Neville#tableau} returns them. */
    public double[][] tableau() {
        double[][] copy = new double[tableau.length][];
        for (int j = 0; j < copy.length; j++) {
            copy[j] = tableau[j].clone();
        }
        return copy;
    }

    /** The weight s = (t* - t_i) / (t_{i+j} - t_i) with which entry (j, i) blends its parents; j >= 1. */
    public double blend(int j, int i) {
        return blends[j][i];
    }

    /** The Lagrange weight w_i(t*) of constraint i: P(t*) is the sum of w_i(t*) y_i. */
    public double weight(int i) {
        return weights[i];
    }

    /** The sum of the weights, 1 to round-off for any t*: the polynomial reproduces constants. */
    public double weightSum() {
        return weightSum;
    }

    public String valueText(int j, int i) {
        return valueTexts[j][i];
    }

    /** s as a fraction when it is a small one ("1/2"), else as a short decimal; "" on row 0. */
    public String blendText(int j, int i) {
        return blendTexts[j][i];
    }

    public String weightText(int i) {
        return weightTexts[i];
    }

    /** Constraint i's t, as the panel writes it beside its value. */
    public String nodeText(int i) {
        return nodeTexts[i];
    }

    /** w_i(t*) as a small fraction ("-1/6"), or "" when it is none. */
    public String weightFraction(int i) {
        return weightFractions[i];
    }
}
