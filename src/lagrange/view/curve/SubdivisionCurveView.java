package lagrange.view.curve;

import java.util.ArrayList;
import java.util.EnumMap;
import java.util.List;
import java.util.Map;
import java.util.function.IntPredicate;
import lagrange.Subdivision;
import lagrange.curve.CurveSettings;
import lagrange.curve.Curves;
import lagrange.curve.Scheme;
import lagrange.curve.SubdivisionCurve;
import lagrange.files.SnapshotReader;
import lagrange.mode.Mode;
import lagrange.view.CurveStroke;
import lagrange.view.Fonts;
import lagrange.view.NumberedDisk;
import lagrange.view.Panel;
import lagrange.view.PressLayer;
import lagrange.view.View;
import lagrange.draw.Canvas;
import lagrange.files.JsonObject;

/**
 * Draws Part B: the clicked points as numbered disks, their thin control polygon, the thick
 * curve of the lecture's scheme, and, when asked for, the J-spline, the Catmull-Rom curve and the
 * global polynomial in colours of their own, named in a legend.
 */
public final class SubdivisionCurveView implements View {

    public static final int CURVE_COLOUR = 0xFF1040C0;
    static final int J_SPLINE_COLOUR = 0xFFE07800;
    static final int GLOBAL_COLOUR = 0xFF18A038;
    static final int CATMULL_ROM_COLOUR = 0xFF9C27B0;
    static final int POLYGON_COLOUR = 0xFFB8B8B8;
    /** Back to front: the lecture's curve, the one this mode is about, on top. */
    private static final Scheme[] DRAWING_ORDER = {Scheme.GLOBAL, Scheme.J_SPLINE, Scheme.CATMULL_ROM, Scheme.LECTURE};

    private final SubdivisionCurve curve;
    private final Fonts fonts;
    private final Map<Scheme, CurveStroke> strokes = new EnumMap<>(Scheme.class);
    private final PressLayer pressLayer = new PressLayer();

    public SubdivisionCurveView(SubdivisionCurve curve, Fonts fonts) {
        this.curve = curve;
        this.fonts = fonts;
        for (Scheme scheme : Scheme.values()) {
            strokes.put(scheme, new CurveStroke(scheme, colour(scheme)));
        }
    }

    public static int colour(Scheme scheme) {
        return switch (scheme) {
            case LECTURE -> CURVE_COLOUR;
            case J_SPLINE -> J_SPLINE_COLOUR;
            case GLOBAL -> GLOBAL_COLOUR;
            case CATMULL_ROM -> CATMULL_ROM_COLOUR;
        };
    }

    @Override
    public Mode mode() {
        return curve;
    }

    @Override
    public void draw(Canvas g) {
        Curves curves = curve.curves();
        int held = curve.held();
        // first: while a point is held the layer is opaque and covers the background; it has
        // the polygon's edges that stay, as they are at the press
        boolean layered = pressLayer.draw(g, curves, DRAWING_ORDER, strokes,
                layer -> drawControlPolygon(layer, edge -> edge != held - 1 && edge != held));
        drawControlPolygon(g, layered ? edge -> edge == held - 1 || edge == held : edge -> true);

        for (Scheme scheme : DRAWING_ORDER) {
            if (curve.settings().shows(scheme)) {
                strokes.get(scheme).draw(g, curves);
            }
        }
        drawHiddenCurvesDashed(g, curves);

        g.textFont(fonts.text);
        for (int i = 0; i < curve.size(); i++) {
            NumberedDisk.draw(g, curve.x(i), curve.y(i), i);
        }
    }

    /** A curve that lies exactly on one drawn over it, dashed over that one, so that it still shows. */
    private void drawHiddenCurvesDashed(Canvas g, Curves curves) {
        for (int under = 0; under < DRAWING_ORDER.length; under++) {
            for (int over = under + 1; over < DRAWING_ORDER.length; over++) {
                Scheme hidden = DRAWING_ORDER[under];
                Scheme top = DRAWING_ORDER[over];
                if (curve.settings().shows(hidden) && curve.settings().shows(top)
                        && CurveStroke.coincide(curves.points(hidden), curves.points(top))) {
                    strokes.get(hidden).drawDashed(g, curves);
                }
            }
        }
    }

    /**
     * Below the stage, the legend, always and as high as with every curve on, so that turning a
     * curve on or off never moves the stage (issue 27, item 3). Beside it, where there is room,
     * the legend of the curves shown and the t-values of the points (issue 27, item 4).
     */
    @Override
    public List<Panel> panels(boolean beside) {
        CurveLegend legend = new CurveLegend(curve.settings(), SubdivisionCurveView::colour, fonts.text, !beside);
        if (!beside || curve.size() == 0) {
            return List.of(legend);
        }
        return List.of(legend, new TValuesPanel(curve.tValues(), curve.settings().parametrization(), fonts.text));
    }

    /**
     * The thin grey polygon's edges that {@code drawn} chooses (edge i from point i to i + 1),
     * each with butt caps: Java2D fills such a line as one antialiased parallelogram, about four
     * times faster than it strokes the polygon as one polyline (1.5 ms a frame for 30 zigzag
     * points), and each corner it leaves unjoined lies under a point's disk.
     */
    private void drawControlPolygon(Canvas g, IntPredicate drawn) {
        g.stroke(POLYGON_COLOUR);
        g.strokeWeight(1);
        g.strokeCap(Canvas.SQUARE);
        for (int i = 0; i + 1 < curve.size(); i++) {
            if (drawn.test(i)) {
                g.line((float) curve.x(i), (float) curve.y(i), (float) curve.x(i + 1), (float) curve.y(i + 1));
            }
        }
        g.strokeCap(Canvas.ROUND);
    }

    @Override
    public String status() {
        int onCurve = curve.refined().length;
        // refine merges a point dragged exactly onto its neighbour: say so, or the count puzzles
        int distinct = onCurve == 0 ? 0 : (onCurve - 1 >> curve.levels()) + 1;
        String merged = distinct < curve.size() ? " (" + (curve.size() - distinct) + " on its neighbour, merged)" : "";
        CurveSettings settings = curve.settings();
        // a note of what is surprising now goes on a line of its own, below the status
        String swing = settings.shows(Scheme.GLOBAL) && curve.curves().globalLeaves() ? "\nglobal swings out" : "";
        // "level", not "subdivision level": the mode line above names the subdivision, and the
        // status must fit on one line left of the picture
        return "level " + curve.levels() + " of " + Subdivision.MAX_LEVELS
                + "   " + curve.size() + (curve.size() == 1 ? " point" : " points") + merged + ", " + onCurve
                + " on the curve   " + CurveSettings.name(settings.parametrization()) + " t" + swing;
    }

    @Override
    public JsonObject snapshot() {
        List<Object> points = new ArrayList<>();
        for (int i = 0; i < curve.size(); i++) {
            points.add(new JsonObject().put("x", curve.x(i)).put("y", curve.y(i)));
        }
        CurveSettings settings = curve.settings();
        JsonObject json = new JsonObject()
                .put("format", SnapshotReader.FORMAT)
                .put("mode", curve.name())
                .put("points", points)
                .put("levels", curve.levels())
                .put("parametrization", CurveSettings.name(settings.parametrization()))
                .put("jSpline", new JsonObject()
                        .put("shown", settings.shows(Scheme.J_SPLINE))
                        .put("s", settings.s()))
                .put("global", settings.shows(Scheme.GLOBAL));
        if (settings.shows(Scheme.CATMULL_ROM)) {
            json.put("catmullRom", true);
        }
        return json;
    }
}
