package lagrange.view.samples;

import java.util.ArrayList;
import java.util.List;
import lagrange.draw.Canvas;
import lagrange.files.JsonObject;
import lagrange.files.SnapshotReader;
import lagrange.mode.Mode;
import lagrange.samples.FunctionSamples;
import lagrange.samples.SampledFunction;
import lagrange.samples.SampledPolynomial;
import lagrange.samples.SamplesFrame;
import lagrange.view.Fonts;
import lagrange.view.NumberedDisk;
import lagrange.view.Panel;
import lagrange.view.View;
import lagrange.view.plot.FunctionPlotView;

/**
 * Draws the function-samples mode: f faint over [-1, 1], the samples as disks, the polynomial
 * through them (green iterative, red recursive, as in the function plot), and under it the
 * error |P - f| on a log scale; both panels with axes labelled in f's units, and everything
 * clipped to its panel; beside it, the figures ({@link SamplesFiguresPanel}).
 */
public final class FunctionSamplesView implements View {

    static final int FUNCTION_COLOUR = 0xFFA8A8A8;
    static final int AXIS_COLOUR = 0xFF707070;
    static final int GRID_COLOUR = 0xFFE4E4E4;
    static final float SAMPLE_DIAMETER = 11;
    private static final float CURVE_WEIGHT = 2.5f;

    private final FunctionSamples samples;
    private final Fonts fonts;

    public FunctionSamplesView(FunctionSamples samples, Fonts fonts) {
        this.samples = samples;
        this.fonts = fonts;
    }

    @Override
    public Mode mode() {
        return samples;
    }

    @Override
    public void draw(Canvas g) {
        SamplesFrame frame = samples.frame();
        SampledFunction f = samples.function();
        SampledPolynomial p = samples.polynomial();
        g.textFont(fonts.text);
        SamplesAxes.draw(g, frame, f);
        int colour = FunctionPlotView.colour(samples.method());
        double[] columns = samples.columns();
        double[] values = new double[columns.length];
        for (int k = 0; k < columns.length; k++) {
            values[k] = frame.pixelY(f, f.at(columns[k]));
        }
        g.clip(frame.left(), frame.top(), frame.right() - frame.left() + 1, frame.bottom() - frame.top() + 1);
        stroke(g, FUNCTION_COLOUR, 2);
        curve(g, frame, values);
        for (int k = 0; k < columns.length; k++) {
            values[k] = frame.pixelY(f, p.curve()[k]);
        }
        stroke(g, colour, CURVE_WEIGHT);
        curve(g, frame, values);
        g.noClip();
        for (int k = 0; k < columns.length; k++) {
            values[k] = frame.errorY(p.errors()[k]);
        }
        g.clip(frame.left(), frame.errorTop(), frame.right() - frame.left() + 1,
                frame.errorBottom() - frame.errorTop() + 1);
        stroke(g, colour, 1.5f);
        curve(g, frame, values);
        g.noClip();
        drawSamples(g, frame, f, p);
        SamplesAxes.legend(g, frame, f, p.n(), samples.method(), colour);
    }

    private static void stroke(Canvas g, int colour, float weight) {
        g.noFill();
        g.stroke(colour);
        g.strokeWeight(weight);
    }

    /** Stage ys at the columns left..right, pulled to within a panel's height of the frame (see PlotPolyline.onCanvas). */
    private static void curve(Canvas g, SamplesFrame frame, double[] ys) {
        g.beginShape();
        int reach = frame.errorBottom() - frame.top();
        for (int k = 0; k < ys.length; k++) {
            double y = Math.max(frame.top() - reach, Math.min(ys[k], frame.errorBottom() + reach));
            g.vertex(frame.left() + k, (float) y);
        }
        g.endShape();
    }

    /** Each sample a disk at (node, datum); a dragged one joined to f by a thin line; the held one ringed. */
    private void drawSamples(Canvas g, SamplesFrame frame, SampledFunction f, SampledPolynomial p) {
        for (int i = 0; i < p.n(); i++) {
            float x = (float) frame.pixelX(p.node(i));
            float y = (float) frame.pixelY(f, p.datum(i));
            if (samples.offset(i) != 0) {
                g.stroke(AXIS_COLOUR);
                g.strokeWeight(1);
                g.line(x, (float) frame.clampY(frame.pixelY(f, f.at(p.node(i)))), x, y);
            }
            if (i == samples.held()) {
                NumberedDisk.ring(g, x, y, SAMPLE_DIAMETER);
            }
            g.stroke(0);
            g.strokeWeight(1.5f);
            g.fill(255);
            g.ellipse(x, y, SAMPLE_DIAMETER, SAMPLE_DIAMETER);
        }
    }

    /** Beside the stage, the figures ({@link SamplesFiguresPanel}); below it, nothing: the status line has them. */
    @Override
    public List<Panel> panels(boolean beside) {
        return beside ? List.of(new SamplesFiguresPanel(samples, fonts)) : List.of();
    }

    @Override
    public String status() {
        return samples.status();
    }

    @Override
    public int statusColour() {
        return FunctionPlotView.colour(samples.method());
    }

    /** The function, node set, n, method, the offsets when a sample is dragged, and the derived figures. */
    @Override
    public JsonObject snapshot() {
        SampledPolynomial p = samples.polynomial();
        JsonObject json = new JsonObject()
                .put("format", SnapshotReader.FORMAT)
                .put("mode", samples.name())
                .put("function", samples.function().label())
                .put("nodes", samples.nodeSet().label())
                .put("n", samples.n())
                .put("method", samples.method().label());
        if (samples.hasOffsets()) {
            List<Object> offsets = new ArrayList<>();
            for (int i = 0; i < samples.n(); i++) {
                offsets.add(samples.offset(i));
            }
            json.put("offsets", offsets);
        }
        return json.put("maxError", p.maxError()).put("lebesgue", p.lebesgue());
    }
}
