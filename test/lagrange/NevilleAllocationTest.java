package lagrange;

import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.lang.management.ManagementFactory;
import lagrange.Neville.Method;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;

/**
 * The fast path allocates only what it answers with (or one scratch array), so a plot of 600
 * columns per edit makes no garbage per sample; the slow path ({@link ScaledTableau},
 * {@link ScaledDouble}) allocates per blend, and is taken only where the doubles fail. Measured
 * by the JVM's count of bytes allocated by this thread, averaged over many calls after as many
 * to warm up: the JIT can only remove allocations, never add them.
 */
class NevilleAllocationTest {

    private static final double[] TS = {10, 100, 200, 400, 590, 50, 150, 250, 350, 450};
    private static final double[] PS = {500, 300, 200, 400, 300, 1, 2, 3, 4, 5};
    private static final int N = TS.length;
    /** An array's header and padding, at most, on a 64-bit JVM. */
    private static final int HEADER = 24;
    private static final int CALLS = 500;

    private static com.sun.management.ThreadMXBean threads;

    @BeforeAll
    static void theJvmCountsAllocations() {
        assumeTrue(ManagementFactory.getThreadMXBean() instanceof com.sun.management.ThreadMXBean);
        threads = (com.sun.management.ThreadMXBean) ManagementFactory.getThreadMXBean();
        assumeTrue(threads.isThreadAllocatedMemorySupported() && threads.isThreadAllocatedMemoryEnabled());
    }

    /** Bytes allocated by one call, averaged. */
    private static long bytesPerCall(Runnable call) {
        for (int i = 0; i < CALLS; i++) {
            call.run();
        }
        long before = threads.getCurrentThreadAllocatedBytes();
        for (int i = 0; i < CALLS; i++) {
            call.run();
        }
        return (threads.getCurrentThreadAllocatedBytes() - before) / CALLS;
    }

    @ParameterizedTest
    @EnumSource(Method.class)
    void samplingAllocatesNothingPerSample(Method method) {
        double[] at = new double[600];
        java.util.Arrays.setAll(at, x -> x);
        double[] out = new double[at.length];
        long bytes = bytesPerCall(() -> Neville.sample(method, TS, PS, at, out));
        // the one scratch array: less than a byte per sample
        assertTrue(bytes < at.length, bytes + " bytes for " + at.length + " samples");
    }

    @Test
    void evaluatingAllocatesAtMostTheCopyOfTheValues() {
        long iterative = bytesPerCall(() -> Neville.iterative(TS, PS, 433));
        assertTrue(iterative <= 8L * N + HEADER, iterative + " bytes");
        long recursive = bytesPerCall(() -> Neville.recursive(TS, PS, 433));
        assertTrue(recursive < HEADER, recursive + " bytes");
    }

    @Test
    void aTableauAllocatesItsRowsOnly() {
        long bytes = bytesPerCall(() -> Neville.tableau(TS, PS, 433));
        // n rows of n, n-1, .. 1 doubles, and the array of rows
        long rows = 8L * N * (N + 1) / 2 + (N + 1) * (long) HEADER + 8L * N;
        assertTrue(bytes <= rows, bytes + " bytes, the rows take " + rows);
    }

    @Test
    void weightsAllocateTheirArrayOnly() {
        long bytes = bytesPerCall(() -> Neville.weights(TS, 433));
        assertTrue(bytes <= 8L * N + HEADER, bytes + " bytes");
    }
}
