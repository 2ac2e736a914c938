package lagrange.curve;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import lagrange.Neville;
import lagrange.mode.Area;
import org.junit.jupiter.api.Test;

class GlobalCurveTest {

    private static final Area WINDOW = Area.window(600, 600);
    private final GlobalCurve global = new GlobalCurve();

    private static List<double[]> points(double[]... xy) {
        List<double[]> points = new ArrayList<>();
        for (double[] p : xy) {
            points.add(p.clone());
        }
        return points;
    }

    @Test
    void itPassesThroughEveryPointAtItsChordalT() {
        // edges of length 5, 10 and 5 (3-4-5 and 6-8-10 triangles): t = 0, 5, 15, 20
        List<double[]> clicked = points(new double[] {100, 100}, new double[] {103, 104},
                new double[] {109, 112}, new double[] {112, 108});
        global.compute(clicked, WINDOW);
        double[][] samples = global.samples();
        int step = global.samplesPerEdge();
        assertEquals(GlobalCurve.SAMPLES / 3, step);
        assertEquals(3 * step + 1, samples.length);
        for (int i = 0; i < clicked.size(); i++) {
            assertArrayEquals(clicked.get(i), samples[i * step], 1e-12, "point " + i);
        }
        // the sample half way along the middle edge, at t = 10, is P(10) by Neville through t = 0, 5, 15, 20
        double[] ts = {0, 5, 15, 20};
        double x = Neville.iterative(ts, new double[] {100, 103, 109, 112}, 10);
        double y = Neville.iterative(ts, new double[] {100, 104, 112, 108}, 10);
        assertArrayEquals(new double[] {x, y}, samples[step + step / 2], 1e-12);
    }

    @Test
    void twoPointsGiveTheirSegmentAndOneAPoint() {
        global.compute(points(new double[] {100, 200}, new double[] {300, 600}), WINDOW);
        double[][] samples = global.samples();
        int step = global.samplesPerEdge();
        assertArrayEquals(new double[] {200, 400}, samples[step / 2], 1e-12, "the midpoint is half way");
        global.compute(points(new double[] {100, 200}), WINDOW);
        assertEquals(1, global.samples().length);
        assertArrayEquals(new double[] {100, 200}, global.samples()[0]);
        global.compute(points(), WINDOW);
        assertEquals(0, global.samples().length);
        assertFalse(global.leaves());
    }

    @Test
    void consecutiveEqualPointsCountOnceButEqualPointsApartTwice() {
        global.compute(points(new double[] {100, 100}, new double[] {100, 100}, new double[] {200, 100},
                new double[] {100, 100}), WINDOW);
        int step = global.samplesPerEdge();
        assertEquals(GlobalCurve.SAMPLES / 2, step, "three distinct points, two edges");
        assertEquals(2 * step + 1, global.samples().length);
        assertArrayEquals(new double[] {100, 100}, global.samples()[2 * step], 1e-12);
    }

    @Test
    void manyPointsStillGetAFewSamplesAnEdge() {
        List<double[]> clicked = new ArrayList<>();
        for (int i = 0; i < 200; i++) {
            clicked.add(new double[] {100 + i, 300 + (i % 2)});
        }
        global.compute(clicked, WINDOW);
        assertEquals(GlobalCurve.MIN_SAMPLES_PER_EDGE, global.samplesPerEdge());
    }

    @Test
    void theSampleArraysAreReusedWhileThePointsStayAsMany() {
        List<double[]> clicked = points(new double[] {100, 100}, new double[] {200, 300}, new double[] {300, 100});
        global.compute(clicked, WINDOW);
        double[][] first = global.samples();
        double[] row = first[5];
        clicked.get(1)[1] = 250;
        global.compute(clicked, WINDOW);
        assertSame(first, global.samples());
        assertSame(row, global.samples()[5]);
        assertEquals(250, global.samples()[global.samplesPerEdge()][1]);
    }

    @Test
    void itSaysWhenItLeavesTheArea() {
        // eight points zigzagging between 150 and 450: the polynomial swings far out at the ends
        List<double[]> zigzag = new ArrayList<>();
        for (int i = 0; i < 8; i++) {
            zigzag.add(new double[] {50 + 70 * i, i % 2 == 0 ? 150 : 450});
        }
        global.compute(zigzag, WINDOW);
        assertTrue(global.leaves());
        // three points on a line stay on it: within the segment, inside
        global.compute(points(new double[] {100, 100}, new double[] {200, 200}, new double[] {300, 300}), WINDOW);
        assertFalse(global.leaves());
        // at the area's very edge is inside
        global.compute(points(new double[] {0, 0}, new double[] {599, 599}), WINDOW);
        assertFalse(global.leaves());
    }

    @Test
    void samplesAreNevillesBitForBitAtThirtyPoints() {
        // the samples are Neville.sample's, x and y each through the same t-values, exactly
        List<double[]> clicked = new ArrayList<>();
        for (int i = 0; i < 30; i++) {
            clicked.add(new double[] {20 + 19.5 * i, i % 2 == 0 ? 200 + i : 420 - 0.5 * i});
        }
        global.compute(clicked, WINDOW);
        double[][] samples = global.samples();
        int step = global.samplesPerEdge();
        double[] ts = new double[30];
        double[] xs = new double[30];
        double[] ys = new double[30];
        for (int i = 0; i < 30; i++) {
            xs[i] = clicked.get(i)[0];
            ys[i] = clicked.get(i)[1];
            ts[i] = i == 0 ? 0 : ts[i - 1] + Math.hypot(xs[i] - xs[i - 1], ys[i] - ys[i - 1]);
        }
        double[] at = new double[samples.length];
        for (int s = 0; s + 1 < at.length; s++) {
            int edge = s / step;
            at[s] = ts[edge] + (ts[edge + 1] - ts[edge]) * (s % step) / step;
        }
        at[at.length - 1] = ts[29];
        double[] x = new double[at.length];
        double[] y = new double[at.length];
        Neville.sample(Neville.Method.ITERATIVE, ts, xs, at, x);
        Neville.sample(Neville.Method.ITERATIVE, ts, ys, at, y);
        for (int s = 0; s < at.length; s++) {
            assertEquals(x[s], samples[s][0], 0, "x of sample " + s);
            assertEquals(y[s], samples[s][1], 0, "y of sample " + s);
        }
    }
}
