package lagrange.curve;

import java.util.ArrayList;
import java.util.EnumMap;
import java.util.List;
import java.util.Map;
import java.util.function.UnaryOperator;
import lagrange.CatmullRom;
import lagrange.Subdivision;
import lagrange.mode.Area;

/**
 * The curves through the clicked points, each computed again only when what it depends on has
 * changed (the points, the level, the t-values, s) and only when it is asked for, so that a frame
 * without an edit costs nothing, and a drag refines a subdivision curve again only near the
 * dragged point ({@link LocalRefinement}); and, while a point is held, which part of each curve
 * has moved since the press.
 */
public final class Curves {

    /** The curves made of each edge's neighbours alone, which a drag refines again only near the point. */
    private static final Scheme[] SUBDIVISIONS = {Scheme.LECTURE, Scheme.J_SPLINE, Scheme.CATMULL_ROM};

    private final List<double[]> points;
    private final Area area;
    private final CurveSettings settings;
    private final GlobalCurve global = new GlobalCurve();
    private final Map<Scheme, double[][]> computed = new EnumMap<>(Scheme.class);
    /**
     * For a computed subdivision curve that one dragged point has made out of date, that
     * point's index: only the part of the curve near it needs refining again.
     */
    private final Map<Scheme, Integer> movedPoint = new EnumMap<>(Scheme.class);
    private final Map<Scheme, Integer> versions = new EnumMap<>(Scheme.class);
    private final Map<Scheme, MovedParts> moved = new EnumMap<>(Scheme.class);
    private int levels;
    /** Whether the global polynomial was outside the area when last looked at, to say so when it leaves. */
    private boolean globalWasOutside;
    /** How often a curve was computed: tests check that a frame without an edit costs nothing. */
    int computations;
    /** How many points the subdivisions have made: tests check that a drag refines only near the point. */
    int refinedPoints;

    Curves(List<double[]> points, Area area, CurveSettings settings, int levels) {
        this.points = points;
        this.area = area;
        this.settings = settings;
        this.levels = levels;
        for (Scheme scheme : Scheme.values()) {
            versions.put(scheme, 0);
            moved.put(scheme, new MovedParts());
        }
    }

    /**
     * Shows or hides {@code scheme}'s curve; one hidden while a point is held stops being
     * compared with its press, so that no faded copy of it stays on the screen.
     */
    void toggle(Scheme scheme) {
        settings.toggle(scheme);
        if (!settings.shows(scheme)) {
            moved.get(scheme).release();
        }
        if (scheme == Scheme.GLOBAL) {
            globalWasOutside = false;
        }
    }

    /** Points came or went, or the settings changed: every curve is out of date, all of it. */
    void pointsChanged() {
        computed.clear();
        movedPoint.clear();
    }

    /**
     * Point i moved: the global polynomial is out of date everywhere, a subdivision curve only
     * near it, unless another point has moved since that curve was computed.
     */
    void pointMoved(int i) {
        forget(Scheme.GLOBAL);
        for (Scheme scheme : SUBDIVISIONS) {
            if (computed.containsKey(scheme) && movedPoint.getOrDefault(scheme, i) == i) {
                movedPoint.put(scheme, i);
            } else {
                forget(scheme);
            }
        }
    }

    void levelsChanged(int levels) {
        this.levels = levels;
        for (Scheme scheme : SUBDIVISIONS) {
            forget(scheme);
        }
    }

    /** {@code scheme}'s curve is out of date, all of it. */
    void forget(Scheme scheme) {
        computed.remove(scheme);
        movedPoint.remove(scheme);
    }

    /**
     * The curve of {@code scheme} through the points: (m - 1) 2^levels + 1 points for m distinct
     * clicked points for the subdivisions and Catmull-Rom (2^levels samples an edge, as many as the
     * lecture's curve has), {@link #step}-spaced samples for the global one. The
     * array is the model's own: read it, do not keep or change it.
     */
    public double[][] points(Scheme scheme) {
        double[][] curve = computed.get(scheme);
        Integer dragged = movedPoint.remove(scheme);
        if (curve == null || dragged != null) {
            if (curve == null || !LocalRefinement.update(curve, points, dragged, levels, refinement(scheme))) {
                curve = compute(scheme);
                computed.put(scheme, curve);
            }
            versions.merge(scheme, 1, Integer::sum);
            computations++;
            MovedParts parts = moved.get(scheme);
            if (parts.holding()) {
                parts.compare(curve);
            }
        }
        return curve;
    }

    private double[][] compute(Scheme scheme) {
        if (scheme == Scheme.GLOBAL) {
            global.compute(points, area);
            return global.samples();
        }
        return refinement(scheme).apply(points.toArray(double[][]::new));
    }

    /** The subdivision of {@code scheme} with the current level and settings, counting the points it makes. */
    private UnaryOperator<double[][]> refinement(Scheme scheme) {
        return clicked -> {
            double[][] curve = switch (scheme) {
                case LECTURE -> Subdivision.refine(clicked, levels, settings.parametrization());
                case J_SPLINE -> Subdivision.jSpline(clicked, levels, settings.s());
                // a double click is one point, as the subdivisions merge it: an edge of length 0 has no knots
                default -> CatmullRom.sample(mergingRepeats(clicked), 1 << levels, CurveSettings.CATMULL_ROM_ALPHA);
            };
            refinedPoints += curve.length;
            return curve;
        };
    }

    /** The points without consecutive repeats (compared with ==, as the subdivisions merge them). */
    private static double[][] mergingRepeats(double[][] clicked) {
        List<double[]> kept = new ArrayList<>();
        for (double[] p : clicked) {
            double[] last = kept.isEmpty() ? null : kept.get(kept.size() - 1);
            if (last == null || last[0] != p[0] || last[1] != p[1]) {
                kept.add(p);
            }
        }
        return kept.toArray(double[][]::new);
    }

    /** Counts the computations of {@code scheme}'s curve, so that a view redoes its work only after one. */
    public int version(Scheme scheme) {
        return versions.get(scheme);
    }

    /** The curve's points between two of the clicked points: point i of the clicks is at i * step. */
    public int step(Scheme scheme) {
        points(scheme);
        return scheme == Scheme.GLOBAL ? global.samplesPerEdge() : 1 << levels;
    }

    /** Whether the global polynomial leaves the area the points stay in. */
    public boolean globalLeaves() {
        points(Scheme.GLOBAL);
        return global.leaves();
    }

    /**
     * Whether the shown global polynomial has just swung out of the area: out now, and inside
     * (or hidden) when last asked.
     */
    boolean globalJustLeft() {
        boolean outside = settings.shows(Scheme.GLOBAL) && globalLeaves();
        boolean justLeft = outside && !globalWasOutside;
        globalWasOutside = outside;
        return justLeft;
    }

    /** A point is pressed: each shown curve is kept as it is now, to tell what moves. */
    void press() {
        for (Scheme scheme : Scheme.values()) {
            if (settings.shows(scheme)) {
                moved.get(scheme).press(points(scheme));
            }
        }
    }

    void release() {
        moved.values().forEach(MovedParts::release);
    }

    /** Whether a point is held and sample k of {@code scheme}'s curve has moved since its press. */
    public boolean moved(Scheme scheme, int k) {
        points(scheme);
        return moved.get(scheme).moved(k);
    }

    /**
     * {@code scheme}'s curve as it was when the held point was pressed, to be drawn as a ghost;
     * the array is the model's own and reused by the next press.
     */
    public double[][] atPress(Scheme scheme) {
        return moved.get(scheme).atPress();
    }

    /** Counts the presses that kept {@code scheme}'s curve, so that a view redoes its work only after one. */
    public int pressVersion(Scheme scheme) {
        return moved.get(scheme).presses();
    }

    /** Whether a press is held whose copy of {@code scheme}'s curve the moved parts compare with. */
    public boolean comparing(Scheme scheme) {
        return moved.get(scheme).holding();
    }
}
