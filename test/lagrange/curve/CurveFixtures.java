package lagrange.curve;

/** The points the curve mode's model tests click, and how they click and type. */
final class CurveFixtures {

    static final double[][] CLICKS = {{80, 470}, {150, 220}, {260, 330}, {360, 150}, {470, 300}, {540, 480}};

    private CurveFixtures() {
    }

    static void click(SubdivisionCurve curve, double x, double y) {
        curve.press(x, y);
        curve.release();
    }

    static void clickAll(SubdivisionCurve curve, double[][] clicks) {
        for (double[] c : clicks) {
            curve.press(c[0], c[1]);
            curve.release();
        }
    }

    static void keys(SubdivisionCurve curve, String typed) {
        for (char key : typed.toCharArray()) {
            curve.key(key, 0, 0);
        }
    }
}
