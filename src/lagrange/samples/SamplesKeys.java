package lagrange.samples;

import static lagrange.samples.FunctionSamples.MAX_NODES;
import static lagrange.samples.FunctionSamples.MAX_RECURSIVE_NODES;
import static lagrange.samples.FunctionSamples.MIN_NODES;

import lagrange.Neville.Method;

/**
 * What each key does in the samples mode, as its help line lists them: 'f' the next function,
 * 'c' the other node set, ',' and '.' one node fewer or more (2 to 40), 'r' and 'i' Neville's
 * method, the recursion only up to {@link FunctionSamples#MAX_RECURSIVE_NODES} nodes.
 */
final class SamplesKeys {

    private SamplesKeys() {
    }

    /** Does what {@code key} asks of the mode; returns what the mode should say ("" for nothing). */
    static String type(FunctionSamples samples, char key) {
        switch (key) {
            case 'f', 'F' -> samples.resampled(samples.function().next(), samples.nodeSet(), samples.n());
            case 'c', 'C' -> samples.resampled(samples.function(), samples.nodeSet().other(), samples.n());
            case ',' -> {
                return fewer(samples);
            }
            case '.' -> {
                return more(samples);
            }
            case 'r', 'R' -> {
                return recursive(samples);
            }
            case 'i', 'I' -> samples.use(Method.ITERATIVE);
            default -> {
                // a key of another mode, or none: nothing happens
            }
        }
        return "";
    }

    private static String fewer(FunctionSamples samples) {
        if (samples.n() == MIN_NODES) {
            return "at least " + MIN_NODES + " nodes: through fewer the polynomial is a constant";
        }
        samples.resampled(samples.function(), samples.nodeSet(), samples.n() - 1);
        return "";
    }

    /** One node more; the recursion gives way to the iteration past its limit, and says so. */
    private static String more(FunctionSamples samples) {
        if (samples.n() == MAX_NODES) {
            return "at most " + MAX_NODES + " nodes here";
        }
        samples.resampled(samples.function(), samples.nodeSet(), samples.n() + 1);
        if (samples.method() == Method.RECURSIVE && samples.n() > MAX_RECURSIVE_NODES) {
            samples.use(Method.ITERATIVE);
            return recursionLimit(samples.n()) + ": iterative now";
        }
        return "";
    }

    private static String recursive(FunctionSamples samples) {
        if (samples.n() > MAX_RECURSIVE_NODES) {
            return recursionLimit(samples.n()) + ": staying iterative";
        }
        samples.use(Method.RECURSIVE);
        return "";
    }

    private static String recursionLimit(int n) {
        return "the recursion makes 2^" + n + " - 1 calls a sample for " + n + " nodes; it draws at most "
                + MAX_RECURSIVE_NODES;
    }
}
