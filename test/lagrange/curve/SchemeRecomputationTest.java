package lagrange.curve;

import static lagrange.curve.CurveFixtures.CLICKS;
import static lagrange.curve.CurveFixtures.clickAll;
import static lagrange.curve.CurveFixtures.keys;
import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;

import lagrange.CatmullRom;
import org.junit.jupiter.api.Test;

/** When the curve mode's schemes are computed: only after what each depends on changed, never hidden, near a drag only. */
class SchemeRecomputationTest {

    private final SubdivisionCurve curve = new SubdivisionCurve(600, 600);
    private final Curves curves = curve.curves();

    /** A drag recomputes the Catmull-Rom curve only near the point, and the result is the whole curve's, to the bit. */
    @Test
    void aDragRecomputesCatmullRomOnlyNearThePointToTheBit() {
        double[][] zigzag = new double[14][];
        for (int i = 0; i < zigzag.length; i++) {
            zigzag[i] = new double[] {30 + 40 * i, i % 2 == 0 ? 200 : 400 + 3 * i};
        }
        clickAll(curve, zigzag);
        keys(curve, "c");
        curves.points(Scheme.CATMULL_ROM);
        int made = curves.refinedPoints;
        curve.press(zigzag[7][0], zigzag[7][1]);
        curve.drag(zigzag[7][0] + 13, zigzag[7][1] - 31);
        zigzag[7] = new double[] {zigzag[7][0] + 13, zigzag[7][1] - 31};
        assertArrayEquals(CatmullRom.sample(zigzag, 8, 0.5), curves.points(Scheme.CATMULL_ROM));
        assertEquals(10 * 8 + 1, curves.refinedPoints - made, "points 2 to 12: ten edges, not thirteen");
    }

    @Test
    void eachCurveIsComputedOnlyWhenWhatItDependsOnChanged() {
        clickAll(curve, CLICKS);
        keys(curve, "jgc");
        curves.points(Scheme.LECTURE);
        curves.points(Scheme.J_SPLINE);
        curves.points(Scheme.GLOBAL);
        curves.points(Scheme.CATMULL_ROM);
        int catmullRom = curves.version(Scheme.CATMULL_ROM);
        int lecture = curves.version(Scheme.LECTURE);
        int jSpline = curves.version(Scheme.J_SPLINE);
        int global = curves.version(Scheme.GLOBAL);
        for (int frame = 0; frame < 3; frame++) {
            for (Scheme scheme : Scheme.values()) {
                curves.points(scheme);
            }
        }
        assertEquals(lecture, curves.version(Scheme.LECTURE), "frames without an edit cost nothing");
        assertEquals(jSpline, curves.version(Scheme.J_SPLINE));
        assertEquals(global, curves.version(Scheme.GLOBAL));
        assertEquals(catmullRom, curves.version(Scheme.CATMULL_ROM));
        keys(curve, "]");
        assertEquals(jSpline + 1, versionsAfterAFrame(Scheme.J_SPLINE), "s changes the J-spline");
        assertEquals(lecture, curves.version(Scheme.LECTURE), "but not the lecture's curve");
        assertEquals(global, curves.version(Scheme.GLOBAL));
        keys(curve, "u");
        assertEquals(lecture + 1, versionsAfterAFrame(Scheme.LECTURE), "the t-values change the lecture's curve");
        assertEquals(jSpline + 1, curves.version(Scheme.J_SPLINE), "not the J-spline");
        assertEquals(global, curves.version(Scheme.GLOBAL), "nor the global one, always chordal");
        assertEquals(catmullRom, curves.version(Scheme.CATMULL_ROM), "nor Catmull-Rom, always centripetal");
        keys(curve, "R");
        assertEquals(lecture + 2, versionsAfterAFrame(Scheme.LECTURE), "the level changes both subdivisions");
        assertEquals(jSpline + 2, curves.version(Scheme.J_SPLINE));
        assertEquals(global, curves.version(Scheme.GLOBAL), "but not the polynomial");
        assertEquals(catmullRom + 1, curves.version(Scheme.CATMULL_ROM), "and its points per edge");
        curve.press(CLICKS[2][0], CLICKS[2][1]);
        curve.drag(CLICKS[2][0] + 5, CLICKS[2][1]);
        assertEquals(global + 1, versionsAfterAFrame(Scheme.GLOBAL), "a moved point changes every curve");
        assertEquals(lecture + 3, curves.version(Scheme.LECTURE));
        assertEquals(jSpline + 3, curves.version(Scheme.J_SPLINE));
        assertEquals(catmullRom + 2, curves.version(Scheme.CATMULL_ROM));
    }

    private int versionsAfterAFrame(Scheme asked) {
        for (Scheme scheme : Scheme.values()) {
            curves.points(scheme);
        }
        return curves.version(asked);
    }

    @Test
    void aHiddenCurveIsNotComputed() {
        clickAll(curve, CLICKS);
        curve.press(CLICKS[2][0], CLICKS[2][1]);
        curve.drag(300, 300);
        curve.release();
        curve.refined();
        assertEquals(0, curves.version(Scheme.J_SPLINE));
        assertEquals(0, curves.version(Scheme.GLOBAL));
        assertEquals(0, curves.version(Scheme.CATMULL_ROM));
        assertFalse(curves.comparing(Scheme.GLOBAL), "a hidden curve keeps no copy at a press");
        assertFalse(curves.comparing(Scheme.CATMULL_ROM));
    }
}
