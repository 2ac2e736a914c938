package lagrange.fuzz;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.lang.management.ManagementFactory;

/**
 * What one input may cost a reader: at most {@link #MOST_SECONDS} of the thread's processor time
 * (uninstrumented; see {@link #FUZZING_SLOWDOWN}) and {@link #MOST_BYTES} allocated. Processor
 * time rather than the clock, so that a machine shared with other builds does not fail a fuzz
 * run; allocation rather than the heap, which the fuzzer's own garbage fills. Both as the JVM
 * counts them for the current thread (HotSpot's com.sun.management.ThreadMXBean).
 */
final class Budget {

    static final double MOST_SECONDS = 1;
    static final long MOST_BYTES = 64L << 20;
    /**
     * How much slower Jazzer's coverage instrumentation makes a reader when fuzzing: the seed of
     * 1,000 points at level 8 opens and draws in 0.11 to 0.36 s plain and took 1.07 s
     * instrumented. When fuzzing, the time allowed is this many times {@link #MOST_SECONDS}, so
     * that only an input slow in itself is a finding; the normal test run replays every input
     * uninstrumented against {@link #MOST_SECONDS} itself. Allocation is not slowed.
     */
    static final double FUZZING_SLOWDOWN = 5;

    private static final com.sun.management.ThreadMXBean THREADS =
            (com.sun.management.ThreadMXBean) ManagementFactory.getThreadMXBean();

    /** What a reader does with one input. */
    interface Reading<T> {
        T read() throws Exception;
    }

    private Budget() {
    }

    /**
     * The reading's result, after checking that it stayed within the budget; what it threw is
     * thrown on, for the target to judge. A reading over the budget is timed once more before it
     * fails: the first reading of a JVM also pays for loading (and, when fuzzing, instrumenting)
     * every class the reader needs, hundreds of milliseconds and megabytes that are not the
     * input's; a reader that is slow or greedy on the input itself is so the second time too.
     */
    static <T> T within(String what, Reading<T> reading) throws Exception {
        Cost first = new Cost();
        try {
            return reading.read();
        } finally {
            first.stop();
            if (first.over()) {
                Cost again = new Cost();
                try {
                    reading.read();
                } catch (Exception sameAsFirst) {
                    // the first reading's outcome is the one the target judges
                } finally {
                    again.stop();
                }
                assertTrue(again.seconds <= mostSeconds(), what + " took " + again.seconds + " s of processor time ("
                        + first.seconds + " s the first time)");
                assertTrue(again.bytes <= MOST_BYTES, what + " allocated " + (again.bytes >> 20) + " MB ("
                        + (first.bytes >> 20) + " MB the first time)");
            }
        }
    }

    /** The processor time one input may take in this run. */
    static double mostSeconds() {
        return QuietReplay.fuzzing() ? MOST_SECONDS * FUZZING_SLOWDOWN : MOST_SECONDS;
    }

    /** The current thread's processor time and allocation from its making to {@link #stop()}. */
    private static final class Cost {
        private final long startNanos = THREADS.getCurrentThreadCpuTime();
        private final long startBytes = THREADS.getCurrentThreadAllocatedBytes();
        private double seconds;
        private long bytes;

        void stop() {
            seconds = (THREADS.getCurrentThreadCpuTime() - startNanos) / 1e9;
            bytes = THREADS.getCurrentThreadAllocatedBytes() - startBytes;
        }

        boolean over() {
            return seconds > mostSeconds() || bytes > MOST_BYTES;
        }
    }
}
