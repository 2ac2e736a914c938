package lagrange.curve;

/**
 * The curves the curve mode can draw through the same clicked points, for the lecture's "other
 * schemes": they trade interpolation, smoothness and local control differently.
 */
public enum Scheme {
    /** The lecture's subdivision: Neville through each edge's 4 neighbours, t from a {@code Parametrization}. */
    LECTURE,
    /** Rossignac and Schaefer's J_s split-and-tweak subdivision: s slides from interpolating to smoothing. */
    J_SPLINE,
    /**
     * The Catmull-Rom spline with centripetal knots, by Barry and Goldman's pyramid
     * ({@link lagrange.CatmullRom}): Neville's pyramid over each edge's 4 neighbours, stopped below its top.
     */
    CATMULL_ROM,
    /** One polynomial P(t) = (x(t), y(t)) through all the points by Neville, with chordal t. */
    GLOBAL
}
