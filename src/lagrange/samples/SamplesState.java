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

    public SamplesState {
        offsets = List.copyOf(offsets);
    }
}
