package lagrange;

import static lagrange.SubdivisionFixtures.combine;
import static lagrange.SubdivisionFixtures.move;
import static lagrange.SubdivisionFixtures.parse;
import static lagrange.SubdivisionFixtures.wiggle;
import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.Arrays;
import lagrange.Subdivision.Parametrization;
import lagrange.SubdivisionFixtures.Scheme;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.junit.jupiter.params.provider.EnumSource;
import org.junit.jupiter.params.provider.ValueSource;

/** The three parametrizations against Neville's weights, and the motions they commute with. */
class SubdivisionSchemesTest {

    /** Round-off of double, relative to the size of the coordinates. */
    private static final double ROUND_OFF = 1e-12;

    /** Irregular integer points: UNIFORM ignores the lengths, and the weights are exact. */
    @ParameterizedTest
    @CsvSource({
        "0 0; 1 0; 101 7; 102 -40; 500 500; 501 500",
        "3; -7; 250; 251; 0",
        "0 0 0; 0 0 1; 30 20 10; -5 600 2",
    })
    void uniformGivesTheFourPointWeightsWhateverTheEdgeLengths(String polyline) {
        double[][] points = parse(polyline);
        double[][] refined = Subdivision.refine(points, 1, Parametrization.UNIFORM);
        int last = points.length - 1;
        double[] inside = {-1.0 / 16, 9.0 / 16, 9.0 / 16, -1.0 / 16};
        double[] start = {3.0 / 8, 6.0 / 8, -1.0 / 8};
        double[] end = {-1.0 / 8, 6.0 / 8, 3.0 / 8};
        assertArrayEquals(combine(start, points, 0), refined[1]);
        assertArrayEquals(combine(end, points, last - 2), refined[2 * last - 1]);
        for (int i = 1; i < last - 1; i++) {
            assertArrayEquals(combine(inside, points, i - 1), refined[2 * i + 1], "edge " + i);
        }
    }

    /**
     * Each new point is the sum of Neville.weights(ts, middle) times the neighbours, with t steps
     * of the edge length (CHORDAL) or its square root (CENTRIPETAL), to the bit. The lengths of
     * the rows are integers (the steps of CENTRIPETAL too), and the first polylines are symmetric
     * about the origin, where b - a and b + a differ most.
     */
    @ParameterizedTest
    @CsvSource({
        "CHORDAL, -1 0; 1 0, 2",
        "CHORDAL, -2 0; 2 0; 2 3; -2 3, 4 3 4",
        "CHORDAL, 0 -5; 0 5; 12 10; 12 -10; 0 -15, 10 13 20 13",
        "CHORDAL, 0; 3; 1; 8; 0, 3 2 7 8",
        "CENTRIPETAL, -8 0; 8 0; 8 9; -8 9, 4 3 4",
        "CENTRIPETAL, 0 0; 4 0; 4 9; 20 9; 20 34, 2 3 4 5",
        "CENTRIPETAL, 0 0 0; 1 0 0; 2 4 8; 2 4 17, 1 3 3",
        "UNIFORM, -2 0; 2 0; 2 3; -2 3; 7 7, 1 1 1 1",
    })
    void newPointsUseNevillesWeightsAtTheMiddleOfTheEdge(Parametrization parametrization,
            String polyline, String tSteps) {
        double[][] points = parse(polyline);
        double[] steps = Arrays.stream(tSteps.split(" ")).mapToDouble(Double::parseDouble)
                .toArray();
        double[][] refined = Subdivision.refine(points, 1, parametrization);
        for (int e = 0; e < steps.length; e++) {
            int first = Math.max(0, e - 1);
            int last = Math.min(steps.length, e + 2);
            double[] ts = new double[last - first + 1];
            for (int k = 1; k < ts.length; k++) {
                ts[k] = ts[k - 1] + steps[first + k - 1];
            }
            double middle = (ts[e - first] + ts[e - first + 1]) / 2;
            assertArrayEquals(combine(Neville.weights(ts, middle), points, first),
                    refined[2 * e + 1], "edge " + e);
        }
    }

    /**
     * Chordal and centripetal t differ on uneven edges; on equal edges all three agree in the
     * first round (the next has the uneven edges of the four-point scheme).
     */
    @ParameterizedTest
    @ValueSource(ints = {1, 4})
    void theParametrizationsDifferOnlyOnUnevenEdges(int levels) {
        double[][] uneven = parse("0 0; 1 0; 1 10; 30 10; 30 11");
        double[][] chordal = Subdivision.refine(uneven, levels, Parametrization.CHORDAL);
        double[][] centripetal = Subdivision.refine(uneven, levels, Parametrization.CENTRIPETAL);
        double[][] uniform = Subdivision.refine(uneven, levels, Parametrization.UNIFORM);
        for (double[][] other : new double[][][] {centripetal, uniform}) {
            assertEquals(false, Arrays.deepEquals(chordal, other));
        }
        assertEquals(false, Arrays.deepEquals(centripetal, uniform));
        double[][] even = parse("0 0; 3 4; 6 0; 9 4; 12 0");
        double[][] expected = Subdivision.refine(even, 1, Parametrization.UNIFORM);
        assertArrayEquals(expected, Subdivision.refine(even, 1, Parametrization.CHORDAL));
        assertArrayEquals(expected, Subdivision.refine(even, 1, Parametrization.CENTRIPETAL));
    }

    /** refine(M P) = M refine(P) for M = rotation by angle, uniform scale, then translation. */
    @ParameterizedTest
    @CsvSource({
        "0.5, 1, 0, 0, 4",
        "2, 3.5, 100, -40, 6",
        "-1.2, 0.01, 1e3, 1e3, 8",
        "3.1, 250, 0, 7, 3",
    })
    void rigidMotionWithScaleCommutesWithRefine(double angle, double scale, double tx, double ty,
            int levels) {
        double[][] points = wiggle(12);
        double cos = scale * Math.cos(angle);
        double sin = scale * Math.sin(angle);
        double[][] moved = new double[points.length][];
        for (int i = 0; i < points.length; i++) {
            moved[i] = move(points[i], cos, sin, tx, ty);
        }
        double size = Math.abs(tx) + Math.abs(ty) + scale * 20;
        for (Scheme scheme : Scheme.values()) {
            double[][] refined = scheme.refine(points, levels);
            double[][] refinedMoved = scheme.refine(moved, levels);
            for (int k = 0; k < refined.length; k++) {
                assertArrayEquals(move(refined[k], cos, sin, tx, ty), refinedMoved[k],
                        ROUND_OFF * size, scheme + ", point " + k);
            }
        }
    }

    /**
     * Scaling by 2^k is exact, and so is every step inside: bit for bit, at 1e200 or 1e-200, and
     * near the top of the range, where refine scales down. The exponents are even so that the
     * square roots of CENTRIPETAL scale exactly too.
     */
    @ParameterizedTest
    @EnumSource(Scheme.class)
    void scalingByAPowerOfTwoCommutesExactly(Scheme scheme) {
        double[][] points = wiggle(7);
        double[][] refined = scheme.refine(points, 6);
        for (int exponent : new int[] {-664, -100, 2, 100, 664, 1014}) {
            double[][] scaled = new double[points.length][];
            for (int i = 0; i < points.length; i++) {
                scaled[i] = new double[] {
                    Math.scalb(points[i][0], exponent), Math.scalb(points[i][1], exponent)};
            }
            double[][] refinedScaled = scheme.refine(scaled, 6);
            for (int k = 0; k < refined.length; k++) {
                assertEquals(Math.scalb(refined[k][0], exponent), refinedScaled[k][0], 0);
                assertEquals(Math.scalb(refined[k][1], exponent), refinedScaled[k][1], 0);
            }
        }
    }
}
