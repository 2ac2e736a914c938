package lagrange.bench;

import java.util.concurrent.TimeUnit;
import lagrange.Barycentric;
import lagrange.Neville.Method;
import lagrange.Neville;
import lagrange.plot.FunctionPlot;
import org.apache.commons.math3.analysis.polynomials.PolynomialFunctionLagrangeForm;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OperationsPerInvocation;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.Warmup;

/**
 * One Part A plot, the polynomial through n constraints at the 600 pixel columns, by each
 * evaluator; the score is nanoseconds per sample (one invocation is {@link #SAMPLES} of them).
 * commons-math3 and the barycentric form build their polynomial once per plot, inside the
 * measured call, as a plot after each drag would.
 */
@State(Scope.Thread)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.NANOSECONDS)
@Fork(value = 1, jvmArgsAppend = "-Djava.awt.headless=true")
@Warmup(iterations = 3, time = 1)
@Measurement(iterations = 5, time = 1)
public class PlotBenchmark {

    static final int SAMPLES = 600;

    /** 10 is FunctionPlot.MAX_CONSTRAINTS, the sketch's largest n; 15 is beyond it. */
    @Param({"5", "10", "15"})
    int n;

    double[] ts;
    double[] ps;
    final double[] columns = new double[SAMPLES];
    final double[] curve = new double[SAMPLES];

    /** Nodes spread over the window like a user's, with the lecture's kind of heights. */
    @Setup
    public void constraints() {
        ts = new double[n];
        ps = new double[n];
        java.util.Random random = new java.util.Random(n);
        for (int i = 0; i < n; i++) {
            ts[i] = 10 + i * (580.0 / (n - 1)) + (i == 0 || i == n - 1 ? 0 : random.nextInt(21) - 10);
            ps[i] = 150 + random.nextInt(400);
        }
        java.util.Arrays.setAll(columns, x -> x);
    }

    @Benchmark
    @OperationsPerInvocation(SAMPLES)
    public double[] recursive() {
        Neville.sample(Method.RECURSIVE, ts, ps, columns, curve);
        return curve;
    }

    @Benchmark
    @OperationsPerInvocation(SAMPLES)
    public double[] iterative() {
        Neville.sample(Method.ITERATIVE, ts, ps, columns, curve);
        return curve;
    }

    @Benchmark
    @OperationsPerInvocation(SAMPLES)
    public double[] commonsMath3() {
        PolynomialFunctionLagrangeForm polynomial = new PolynomialFunctionLagrangeForm(ts, ps);
        for (int x = 0; x < SAMPLES; x++) {
            curve[x] = polynomial.value(columns[x]);
        }
        return curve;
    }

    @Benchmark
    @OperationsPerInvocation(SAMPLES)
    public double[] barycentric() {
        Barycentric polynomial = new Barycentric(ts, ps);
        for (int x = 0; x < SAMPLES; x++) {
            curve[x] = polynomial.value(columns[x]);
        }
        return curve;
    }
}
