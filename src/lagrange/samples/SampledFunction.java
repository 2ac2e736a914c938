package lagrange.samples;

import java.util.Locale;

/**
 * The functions the mode samples, each on its own interval: Runge's 1/(1 + 25 x^2), whose
 * equispaced interpolants diverge near the ends (Runge 1901); |x|, which is not smooth at 0;
 * sin(pi x) and e^x, smooth everywhere, whose interpolants converge at any nodes. The range is
 * what the plot shows of each, with room above and below for the polynomial's swings. They are
 * evaluated by StrictMath, whose results are fixed to the bit: Math.sin and exp may differ by an
 * ulp between the JVM and the browser.
 */
public enum SampledFunction {

    RUNGE("Runge", "1/(1 + 25x\u00b2)", -0.5, 1.5) {
        @Override
        public double at(double x) {
            return 1 / (1 + 25 * x * x);
        }
    },
    ABS("|x|", "|x|", -0.5, 1.5) {
        @Override
        public double at(double x) {
            return Math.abs(x);
        }
    },
    SIN("sin(\u03c0x)", "sin(\u03c0x)", -2, 2) {
        @Override
        public double at(double x) {
            return StrictMath.sin(Math.PI * x);
        }
    },
    EXP("e^x", "e^x", -1, 3) {
        @Override
        public double at(double x) {
            return StrictMath.exp(x);
        }
    };

    /** Every function is sampled on [-1, 1]. */
    public static final double A = -1;
    public static final double B = 1;

    private final String title;
    private final String formula;
    private final double low;
    private final double high;

    SampledFunction(String title, String formula, double low, double high) {
        this.title = title;
        this.formula = formula;
        this.low = low;
        this.high = high;
    }

    /** f(x). */
    public abstract double at(double x);

    /** The name the status line gives it: "Runge", "|x|", "sin(πx)", "e^x". */
    public String title() {
        return title;
    }

    /** Its formula, for the plot's legend. */
    public String formula() {
        return formula;
    }

    /** The lowest value the plot shows, in f's units. */
    public double low() {
        return low;
    }

    /** The highest value the plot shows, in f's units. */
    public double high() {
        return high;
    }

    /** The name files give it: "runge", "abs", "sin", "exp". */
    public String label() {
        return name().toLowerCase(Locale.ROOT);
    }

    /** The next function, for the key that cycles them. */
    public SampledFunction next() {
        return values()[(ordinal() + 1) % values().length];
    }
}
