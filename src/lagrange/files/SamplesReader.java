package lagrange.files;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import lagrange.Neville.Method;
import lagrange.samples.NodeSet;
import lagrange.samples.SampledFunction;
import lagrange.samples.SamplesState;

/**
 * The function-samples mode's fields: {@code function} ("runge", "abs", "sin", "exp"),
 * {@code nodes} ("equispaced", "chebyshev"), {@code n}, {@code method} (iterative when absent)
 * and {@code offsets}, one number a node, absent when no sample is dragged. The derived
 * {@code maxError} and {@code lebesgue} follow from the rest and are not read.
 */
final class SamplesReader {

    private static final List<String> FUNCTIONS = Arrays.stream(SampledFunction.values()).map(SampledFunction::label).toList();
    private static final List<String> NODE_SETS = Arrays.stream(NodeSet.values()).map(NodeSet::label).toList();
    private static final List<String> METHODS = Arrays.stream(Method.values()).map(Method::label).toList();

    private SamplesReader() {
    }

    static SamplesState read(Fields file) throws ReadProblem {
        SampledFunction function = SampledFunction.valueOf(file.choice("function", FUNCTIONS).toUpperCase(Locale.ROOT));
        NodeSet nodes = NodeSet.valueOf(file.choice("nodes", NODE_SETS).toUpperCase(Locale.ROOT));
        int n = file.integer("n");
        Method method = file.has("method")
                ? Method.valueOf(file.choice("method", METHODS).toUpperCase(Locale.ROOT)) : Method.ITERATIVE;
        List<Double> offsets = new ArrayList<>();
        if (file.has("offsets")) {
            offsets.addAll(file.numbers("offsets"));
        }
        return new SamplesState(function, nodes, n, method, offsets);
    }
}
