package lagrange.mode;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import lagrange.animation.AnimationModel;
import lagrange.animation.Keyframe;
import lagrange.curve.SubdivisionCurve;
import lagrange.plot.FunctionPlot;
import lagrange.samples.FunctionSamples;
import lagrange.samples.SampledPolynomial;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

/**
 * The rule for every mode: a drag only ever moves something that still exists. A key pressed
 * while the button is held either leaves the drag on the same thing or ends it. So after a press
 * on a thing, a key and a drag, every other thing is where the key left it, and the grabbed one
 * either followed the mouse (if it still exists) or did not move.
 */
class KeysWhileDraggingTest {


    private static void send(Mode mode, char key, double mouseX, double mouseY) {
        if (key == '\t') {
            mode.release();
        } else {
            mode.key(key, mouseX, mouseY);
        }
    }

    @ParameterizedTest(name = "key {0}")
    @ValueSource(chars = {'0', '1', '2', '3', '4', '5', '9', ',', '.', 'r', 'R', 'i', 's', 'S', ' ', '\b', '\u007f',
        '+', '=', '-', 'c', 'C', 'e', 'E', 't', 'T', 'a', 'A', '[', ']', 'g', 'p', 'P', 'j', 'u', 'v', 'o', '\t', 'x'})
    void theFunctionPlotDragsOnlyAPointStillInUse(char key) {
        FunctionPlot plot = new FunctionPlot(600, 600);
        plot.press(590, 300); // point 4
        send(plot, key, 590, 300);
        List<double[]> before = points(plot);
        int grabbed = plot.selected();
        plot.drag(300, 100);
        List<double[]> after = points(plot);
        for (int i = 0; i < after.size(); i++) {
            if (i == 4 && grabbed == 4 && Arrays.equals(after.get(i), new double[] {300, 100})) {
                continue; // the drag went on with the point it grabbed
            }
            assertArrayEquals(before.get(i), after.get(i), "point " + i + " stays");
        }
        if ("rRieEtT".indexOf(key) >= 0) {
            assertArrayEquals(new double[] {300, 100}, after.get(4), "a key that changes no point leaves the drag on");
        }
    }

    @ParameterizedTest(name = "key {0}")
    @ValueSource(chars = {'0', '1', '2', '9', ',', '.', 'r', 'R', 'i', 's', 'S', ' ', '\b', '\u007f',
        '+', '=', '-', 'c', 'C', 'e', 'E', 'a', 'A', '[', ']', 'g', 'p', 'P', 'j', 'u', 'v', 'o', '\t', 'x'})
    void theCurveDragsOnlyAPointStillThere(char key) {
        SubdivisionCurve curve = new SubdivisionCurve(600, 600);
        curve.press(100, 100);
        curve.release();
        curve.press(300, 300);
        curve.release();
        curve.press(500, 100); // point 2, held
        send(curve, key, 500, 100);
        List<double[]> before = new ArrayList<>();
        for (int i = 0; i < curve.size(); i++) {
            before.add(new double[] {curve.x(i), curve.y(i)});
        }
        curve.drag(400, 400);
        curve.refined();
        for (int i = 0; i < curve.size(); i++) {
            double[] point = {curve.x(i), curve.y(i)};
            if (i == 2 && Arrays.equals(point, new double[] {400, 400})) {
                continue; // the drag went on with the point it grabbed
            }
            assertArrayEquals(before.get(i), point, "point " + i + " stays");
        }
        if ("rRsScC".indexOf(key) >= 0) {
            assertArrayEquals(new double[] {400, 400}, new double[] {curve.x(2), curve.y(2)},
                    "a key that changes no point leaves the drag on");
        }
    }

    @ParameterizedTest(name = "key {0}")
    @ValueSource(chars = {'0', '1', '2', '9', ',', '.', 'r', 'R', 'i', 's', 'S', ' ', '\b', '\u007f',
        '+', '=', '-', 'c', 'C', 'e', 'E', 'a', 'A', '[', ']', 'g', 'p', 'P', 'j', 'u', 'v', 'o', '\t', 'x'})
    void theAnimationDragsOnlyAKeyframeStillThere(char key) {
        AnimationModel model = new AnimationModel(600, 600);
        model.press(100, 100);
        model.release();
        model.press(300, 300);
        model.release();
        model.press(500, 100);
        model.release();
        model.press(500, 100); // keyframe 2, held
        send(model, key, 500, 100);
        List<Keyframe> before = model.keyframes();
        int grabbed = model.selected();
        model.drag(400, 400);
        List<Keyframe> after = model.keyframes();
        assertEquals(before.size(), after.size());
        for (int i = 0; i < after.size(); i++) {
            if (i == 2 && grabbed == 2 && after.get(i).equals(before.get(i).withPosition(400, 400))) {
                continue; // the drag went on with the keyframe it grabbed
            }
            assertEquals(before.get(i), after.get(i), "keyframe " + i + " stays");
        }
        if ("+-caAg".indexOf(key) >= 0) {
            assertEquals(before.get(2).withPosition(400, 400), after.get(2), "an edit of the held keyframe leaves the drag on");
        }
    }

    @ParameterizedTest(name = "key {0}")
    @ValueSource(chars = {'0', '1', '9', ',', '.', 'r', 'R', 'i', 'I', 'f', 'F', 'c', 'C', 's', ' ', '\b',
        '+', '-', 'a', '[', ']', 'g', 'p', 'j', 'u', 'v', 'o', '\t', 'x'})
    void theFunctionSamplesDragOnlyASampleStillThere(char key) {
        FunctionSamples samples = new FunctionSamples(new Area(10, 122, 590, 524));
        SampledPolynomial p = samples.polynomial();
        double x = samples.frame().pixelX(p.node(5));
        double y = samples.frame().pixelY(samples.function(), p.datum(5));
        samples.press(x, y); // sample 5, at x = 0
        send(samples, key, x, y);
        double[] before = data(samples);
        boolean held = samples.held() == 5;
        samples.drag(x, y + 30);
        double[] after = data(samples);
        assertEquals(before.length, after.length);
        for (int i = 0; i < after.length; i++) {
            if (i == 5 && held) {
                assertEquals(samples.frame().valueAt(samples.function(), y + 30), after[i], 1e-12,
                        "the drag went on with the sample it grabbed");
                continue;
            }
            assertEquals(before[i], after[i], 0, "sample " + i + " stays");
        }
        if ("rRiI".indexOf(key) >= 0) {
            assertEquals(5, samples.held(), "a key that changes no sample leaves the drag on");
        }
        if ("fFcC,.".indexOf(key) >= 0) {
            assertEquals(-1, samples.held(), "new samples end the drag");
        }
    }

    private static double[] data(FunctionSamples samples) {
        SampledPolynomial p = samples.polynomial();
        double[] data = new double[p.n()];
        for (int i = 0; i < data.length; i++) {
            data[i] = p.datum(i);
        }
        return data;
    }

    private static List<double[]> points(FunctionPlot plot) {
        List<double[]> points = new ArrayList<>();
        for (int i = 0; i < plot.count(); i++) {
            points.add(new double[] {plot.t(i), plot.y(i)});
        }
        return points;
    }
}
