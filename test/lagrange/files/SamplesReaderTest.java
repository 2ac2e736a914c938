package lagrange.files;

import static lagrange.files.Trees.REMOVE;
import static lagrange.files.Trees.list;
import static lagrange.files.Trees.obj;
import static lagrange.files.Trees.with;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Map;
import lagrange.Neville.Method;
import lagrange.mode.Area;
import lagrange.samples.FunctionSamples;
import lagrange.samples.NodeSet;
import lagrange.samples.SampledFunction;
import lagrange.samples.SamplesState;
import org.junit.jupiter.api.Test;

/** A function-samples file: every field read, each problem named by its field. */
class SamplesReaderTest {

    private static Map<String, Object> samples() {
        return obj("format", 1, "mode", "function samples", "function", "runge", "nodes", "chebyshev", "n", 11,
                "method", "recursive", "maxError", 0.109, "lebesgue", 2.49);
    }

    private static SamplesState read(Object tree) throws ReadProblem {
        Snapshot snapshot = SnapshotReader.read(tree);
        return ((Snapshot.Samples) snapshot).state();
    }

    private static void assertProblem(String field, String reasonPart, Object tree) {
        ReadProblem p = assertThrows(ReadProblem.class, () -> SnapshotReader.read(tree));
        assertEquals(field, p.field(), p.getMessage());
        assertTrue(p.reason().contains(reasonPart), p.getMessage());
    }

    @Test
    void theModesNameIsTheModelsOwn() {
        assertEquals(new FunctionSamples(new Area(10, 122, 590, 524)).name(), SnapshotReader.SAMPLES);
    }

    @Test
    void everyFieldIsRead() throws ReadProblem {
        assertEquals(new SamplesState(SampledFunction.RUNGE, NodeSet.CHEBYSHEV, 11, Method.RECURSIVE, List.of()),
                read(samples()));
        SamplesState state = read(with(with(with(samples(), "function", "exp"), "nodes", "equispaced"),
                "offsets", list(0.5, -0.25)));
        assertEquals(new SamplesState(SampledFunction.EXP, NodeSet.EQUISPACED, 11, Method.RECURSIVE,
                List.of(0.5, -0.25)), state, "the model checks the offsets' count");
        assertEquals(Method.ITERATIVE, read(with(samples(), "method", REMOVE)).method(), "iterative when absent");
        assertEquals("Runge, 11 nodes", SnapshotReader.read(with(samples(), "title", "Runge, 11 nodes")).title());
    }

    @Test
    void eachProblemIsNamedByItsField() {
        assertProblem("function", "\"cos\": it must be one of [runge, abs, sin, exp]", with(samples(), "function", "cos"));
        assertProblem("nodes", "\"random\": it must be one of [equispaced, chebyshev]", with(samples(), "nodes", "random"));
        assertProblem("n", "is missing", with(samples(), "n", REMOVE));
        assertProblem("n", "whole number", with(samples(), "n", 2.5));
        assertProblem("method", "one of [recursive, iterative]", with(samples(), "method", "barycentric"));
        assertProblem("offsets", "not an array", with(samples(), "offsets", 3));
        assertProblem("offsets[1]", "the text \"x\", not a finite number", with(samples(), "offsets", list(0, "x")));
        assertProblem("mode", "\"function samples\"", with(samples(), "mode", "painting"));
    }
}
