package lagrange.bench;

import java.util.concurrent.TimeUnit;
import lagrange.Subdivision;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.Warmup;

/** Subdivision.refine of 30 clicked points at every level the sketch allows, 0..MAX_LEVELS. */
@State(Scope.Thread)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MICROSECONDS)
@Fork(value = 1, jvmArgsAppend = "-Djava.awt.headless=true")
@Warmup(iterations = 3, time = 1)
@Measurement(iterations = 5, time = 1)
public class SubdivisionBenchmark {

    static final int POINTS = 30;

    /** Subdivision.MAX_LEVELS is 8; JMH needs the levels as literals. */
    @Param({"0", "1", "2", "3", "4", "5", "6", "7", "8"})
    int levels;

    double[][] points;

    /** A zigzag across the window, as a user clicks a wavy curve. */
    @Setup
    public void points() {
        if (levels > Subdivision.MAX_LEVELS) {
            throw new IllegalStateException("levels " + levels + " beyond MAX_LEVELS");
        }
        points = zigzag(POINTS);
    }

    /**
     * m points zigzagging across a 600 x 600 window, as a user clicks a wavy curve: x evenly
     * from 20 to 580, y alternately 100 and 500 pixels, so consecutive points are far apart.
     */
    public static double[][] zigzag(int m) {
        double[][] zigzag = new double[m][];
        for (int i = 0; i < m; i++) {
            zigzag[i] = new double[] {20 + i * (560.0 / (m - 1)), i % 2 == 0 ? 100 : 500};
        }
        return zigzag;
    }

    @Benchmark
    public double[][] refine() {
        return Subdivision.refine(points, levels);
    }
}
