package lagrange.mode;

/** Wording the modes share, so that every count reads right: "1 keyframe", "2 keyframes". */
public final class Words {

    private Words() {
    }

    /** Below this a whole double is written without ".0"; above it as Java writes doubles (1.0E308). */
    private static final double WHOLE_LIMIT = 1e15;

    /**
     * A number as a refusal writes it, exactly: a whole number below 10^15 as digits alone (100,
     * -3), any other as Java writes a double (0.33, 1.0E308), which reads back to the same double.
     * Never through a long, whose range a file's number can leave.
     */
    public static String number(double v) {
        return v == PortableMath.rint(v) && Math.abs(v) < WHOLE_LIMIT ? Long.toString((long) v) : Double.toString(v);
    }

    /** (x, y) as a refusal writes a point: "(20, 100)". */
    public static String point(double x, double y) {
        return "(" + number(x) + ", " + number(y) + ")";
    }

    /** The count and the noun, plural unless the count is 1: count(1, "point") is "1 point". */
    public static String count(int count, String noun) {
        return count + " " + (count == 1 ? noun : noun + "s");
    }
}
