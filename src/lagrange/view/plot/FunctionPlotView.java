package lagrange.view.plot;

import java.util.ArrayList;
import java.util.List;
import lagrange.Neville.Method;
import lagrange.draw.Canvas;
import lagrange.files.JsonObject;
import lagrange.files.SnapshotReader;
import lagrange.mode.Area;
import lagrange.mode.Mode;
import lagrange.plot.FunctionPlot;
import lagrange.plot.ProbeValues;
import lagrange.plot.Pyramid;
import lagrange.view.Fonts;
import lagrange.view.NumberedDisk;
import lagrange.view.Panel;
import lagrange.view.StillLayer;
import lagrange.view.View;

/**
 * Draws Part A: the polynomial, red when recursive and green when iterative, and its constraints;
 * with 'v', Neville's pyramid over them ({@link PyramidCurves}, {@link PyramidPanel}).
 */
public final class FunctionPlotView implements View, StillLayer.Parts {

    public static final int RECURSIVE_COLOUR = 0xFFE00000;
    public static final int ITERATIVE_COLOUR = 0xFF00A000;
    private static final float CURVE_WEIGHT = 2.5f;

    private final FunctionPlot plot;
    private final Fonts fonts;
    /** The pyramid panel's still part, kept from frame to frame: see {@link PyramidPanel}. */
    private final StillLayer pyramidCells = new StillLayer();

    public FunctionPlotView(FunctionPlot plot, Fonts fonts) {
        this.plot = plot;
        this.fonts = fonts;
    }

    @Override
    public Mode mode() {
        return plot;
    }

    public static int colour(Method method) {
        return method == Method.RECURSIVE ? RECURSIVE_COLOUR : ITERATIVE_COLOUR;
    }

    @Override
    public void draw(Canvas g) {
        draw(g, PyramidCurves.Runs.ALL);
    }

    /**
     * With the pyramid shown and a point selected (the one a drag moves), the level below's
     * runs not through it are still: the key is their samples, with the level and the point.
     */
    @Override
    public Object[] stillKey() {
        Pyramid pyramid = plot.pyramid();
        int held = plot.selected();
        if (held < 0 || !pyramid.isShown() || !pyramid.hasPolynomial()) {
            return null;
        }
        int n = plot.n();
        int level = pyramid.level();
        PyramidCurves.Runs still = stillRuns();
        List<Object> key = new ArrayList<>(List.of(n, level, held));
        // the level below is drawn from level 2 on: level 0's constants are the disks themselves
        for (int i = 0; level >= 2 && i + level - 1 < n; i++) {
            if (still.has(level - 1, i)) {
                key.add(pyramid.curve(level - 1, i));
            }
        }
        return key.toArray();
    }

    @Override
    public void drawStill(Canvas g) {
        PyramidCurves.drawCurves(g, plot.pyramid(), plot.n(), stillRuns());
    }

    @Override
    public void drawMoving(Canvas g) {
        PyramidCurves.Runs still = stillRuns();
        draw(g, (j, i) -> !still.has(j, i));
    }

    /**
     * The runs a layer under the rest may hold: the level below's (one grey, aliased: drawn in
     * any order they give the same pixels) away from the selected point. The chosen level's are
     * drawn each frame, in their order over the grey ones, so that where two cross the same one
     * lies on top as without the layer.
     */
    private PyramidCurves.Runs stillRuns() {
        int level = plot.pyramid().level();
        PyramidCurves.Runs besides = PyramidCurves.Runs.besides(plot.selected());
        return (j, i) -> j < level && besides.has(j, i);
    }

    /** The drawing with only the pyramid's {@code runs}: all of them, or those over a layer of the others. */
    private void draw(Canvas g, PyramidCurves.Runs runs) {
        Pyramid pyramid = plot.pyramid();
        boolean withPyramid = pyramid.isShown() && pyramid.hasPolynomial();
        if (withPyramid) {
            PyramidCurves.drawCurves(g, pyramid, plot.n(), runs);
        }
        double[] curve = plot.curve();
        if (curve != null) {
            g.noFill();
            g.stroke(colour(plot.method()));
            g.strokeWeight(CURVE_WEIGHT);
            PlotPolyline.draw(g, curve);
        }
        ExplanationOverlay.drawCurves(g, plot);
        if (pyramid.isShown()) {
            drawPyramid(g, pyramid, withPyramid);
        }
        ExplanationOverlay.drawAtProbe(g, plot, fonts);
        drawConstraints(g);
    }

    /** The probe with its label at the top of the area, and the dots at t*; the panel is in the column. */
    private void drawPyramid(Canvas g, Pyramid pyramid, boolean withValues) {
        Area area = plot.area();
        float top = (float) area.top() - NumberedDisk.DIAMETER / 2;
        float bottom = (float) area.bottom() + NumberedDisk.DIAMETER / 2;
        g.textFont(fonts.text);
        PyramidCurves.drawProbe(g, pyramid, top, bottom, false);
        if (withValues) {
            PyramidCurves.drawDots(g, pyramid.atProbe(), pyramid.level(), colour(plot.method()));
        }
    }

    /**
     * The explanation's panel ('e'), and Neville's pyramid at t* when it is shown and there is a
     * polynomial: all its rows beside the stage, a few below it. Beside the stage, where a column
     * stands whether or not the pyramid is on, the pyramid's place is not left empty: the
     * weights at t* stand there ({@link ProbeWeightsPanel}).
     */
    @Override
    public List<Panel> panels(boolean beside) {
        List<Panel> panels = new ArrayList<>();
        Panel explanation = ExplanationOverlay.panel(plot, fonts);
        if (explanation != null) {
            panels.add(explanation);
        }
        Pyramid pyramid = plot.pyramid();
        if (pyramid.isShown() && pyramid.hasPolynomial()) {
            panels.add(new PyramidPanel(pyramid.atProbe(), pyramid.level(), colour(plot.method()),
                    beside ? PyramidPanel.ROWS_BESIDE : PyramidPanel.ROWS_BELOW, pyramidCells));
        } else if (beside) {
            panels.add(new ProbeWeightsPanel(plot, fonts, colour(plot.method())));
        }
        return panels;
    }

    @Override
    public String status() {
        String selected = plot.selected() < 0 ? "none (press a point or 0-9)" : Integer.toString(plot.selected());
        return "method: " + plot.method().label() + "   n = " + plot.n() + (plot.n() == 1 ? " point" : " points")
                + "   selected: " + selected;
    }

    @Override
    public int statusColour() {
        return colour(plot.method());
    }

    private void drawConstraints(Canvas g) {
        g.textFont(fonts.text);
        for (int i = 0; i < plot.n(); i++) {
            if (i == plot.selected()) {
                NumberedDisk.ring(g, plot.t(i), plot.y(i), NumberedDisk.DIAMETER);
            }
            NumberedDisk.draw(g, plot.t(i), plot.y(i), i);
        }
    }

    /** The constraints, n, the selection (absent when none) and the method; with the pyramid, its values. */
    @Override
    public JsonObject snapshot() {
        List<Object> constraints = new ArrayList<>();
        for (int i = 0; i < plot.count(); i++) {
            constraints.add(new JsonObject().put("t", plot.t(i)).put("y", plot.y(i)));
        }
        JsonObject json = new JsonObject()
                .put("format", SnapshotReader.FORMAT)
                .put("mode", plot.name())
                .put("constraints", constraints)
                .put("n", plot.n())
                .put("method", plot.method().label());
        if (plot.selected() >= 0) {
            json.put("selected", plot.selected());
        }
        if (plot.explanations().shown() != lagrange.plot.Explanation.OFF) {
            json.put("explain", plot.explanations().shown().label());
        }
        Pyramid pyramid = plot.pyramid();
        if (pyramid.isShown()) {
            json.put("probe", pyramid.probe()).put("level", pyramid.level());
            if (pyramid.hasPolynomial()) {
                ProbeValues values = pyramid.atProbe();
                List<Object> tableau = new ArrayList<>();
                List<Object> weights = new ArrayList<>();
                for (double[] row : values.tableau()) {
                    tableau.add(doubles(row));
                }
                for (int i = 0; i < values.n(); i++) {
                    weights.add(values.weight(i));
                }
                json.put("tableau", tableau).put("weights", weights);
            }
        }
        return json;
    }

    private static List<Object> doubles(double[] row) {
        List<Object> array = new ArrayList<>();
        for (double v : row) {
            array.add(v);
        }
        return array;
    }
}
