package lagrange.samples;

import java.util.List;
import lagrange.Neville.Method;

/**
 * What a saved function-samples mode holds, as a file gives it: read by {@code lagrange.files},
 * applied by {@link FunctionSamples#restore}, which checks it by the mode's own rules.
 *
 * @param function the sampled function
 * @param nodes equispaced or Chebyshev
 * @param n how many nodes
 * @param method recursive or iterative
 * @param offsets each sample's offset from f, in f's units: n of them, or none when none is dragged
 */
public record SamplesState(SampledFunction function, NodeSet nodes, int n, Method method, List<Double> offsets) {

    /** How far an opened sample may lie beyond the plot's range, relatively: round-off, not a pixel. */
    private static final double ROUND_OFF = 1e-12;

    public SamplesState {
        offsets = List.copyOf(offsets);
    }

    /**
     * Why the mode cannot show this state, or "": n outside 2 to 40, the recursion past its
     * limit, not one offset a node (nor none), an offset that takes its sample off the plot.
     */
    String refusal() {
        if (n < FunctionSamples.MIN_NODES || n > FunctionSamples.MAX_NODES) {
            return "n is " + n + ": this mode shows " + FunctionSamples.MIN_NODES + " to " + FunctionSamples.MAX_NODES
                    + " nodes";
        }
        if (method == Method.RECURSIVE && n > FunctionSamples.MAX_RECURSIVE_NODES) {
            return "method is recursive with " + n + " nodes: the recursion draws at most "
                    + FunctionSamples.MAX_RECURSIVE_NODES;
        }
        if (!offsets.isEmpty() && offsets.size() != n) {
            return "offsets has " + offsets.size() + " values for " + n + " nodes: give one a node, or none";
        }
        double[] at = nodes.nodes(n, SampledFunction.A, SampledFunction.B);
        // a sample dragged to the plot's edge may land a rounding beyond it
        double slack = ROUND_OFF * (function.high() - function.low());
        for (int i = 0; i < offsets.size(); i++) {
            double value = function.at(at[i]) + offsets.get(i);
            if (!(value >= function.low() - slack && value <= function.high() + slack)) {
                return "offsets[" + i + "] is " + offsets.get(i) + ": sample " + i + " would be at " + value
                        + ", outside the plot's " + function.low() + " to " + function.high();
            }
        }
        return "";
    }
}
