package lagrange.view;

/** Plane geometry the curve tests measure drawn polylines with, in stage units. */
public final class Geometry {

    private Geometry() {
    }

    /** The distance from p to the chord a-b, as drawn. */
    public static double toSegment(double[] p, double[] a, double[] b) {
        double dx = b[0] - a[0];
        double dy = b[1] - a[1];
        double squared = dx * dx + dy * dy;
        double along = squared == 0 ? 0 : Math.max(0, Math.min(1, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / squared));
        return Math.hypot(p[0] - a[0] - along * dx, p[1] - a[1] - along * dy);
    }
}
