package lagrange;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import net.jqwik.api.constraints.DoubleRange;
import net.jqwik.api.constraints.IntRange;

/** Invariants of CatmullRom.sample on random clicked polylines in the window's pixels. */
class CatmullRomPropertiesTest {

    /** Round-off relative to coordinates of some hundreds: a few dozen operations of 1.1e-16. */
    private static final double ROUND_OFF = 1e-9;

    /** Every point exactly at its index, the right count, every sample finite. */
    @Property
    void passesThroughEveryPointAndCountsRight(@ForAll("clicks") double[][] points,
            @ForAll @IntRange(min = 1, max = 40) int perEdge,
            @ForAll @DoubleRange(min = 0, max = 1) double alpha) {
        double[][] curve = CatmullRom.sample(points, perEdge, alpha);
        assertEquals((points.length - 1) * perEdge + 1, curve.length);
        for (int i = 0; i < points.length; i++) {
            assertArrayEquals(points[i], curve[i * perEdge], 0, "point " + i);
        }
        for (double[] sample : curve) {
            assertTrue(Double.isFinite(sample[0]) && Double.isFinite(sample[1]));
        }
    }

    /**
     * Local control: moving point i changes only the segments from P_i-2 to P_i+2 (each segment is
     * made of its four points), and the others to the bit.
     */
    @Property
    void movingAPointChangesOnlyTheFourSegmentsAroundIt(@ForAll("clicks") double[][] points,
            @ForAll @IntRange(min = 0, max = 11) int moved,
            @ForAll @DoubleRange(min = 1, max = 50) double by,
            @ForAll @DoubleRange(min = 0, max = 1) double alpha) {
        int i = moved % points.length;
        double[][] edited = new double[points.length][];
        for (int k = 0; k < points.length; k++) {
            edited[k] = points[k].clone();
        }
        edited[i][0] += by;
        edited[i][1] += by / 3;
        int perEdge = 4;
        double[][] before = CatmullRom.sample(points, perEdge, alpha);
        double[][] after = CatmullRom.sample(edited, perEdge, alpha);
        for (int k = 0; k < before.length; k++) {
            double segment = (double) k / perEdge;
            if (segment <= i - 2 || segment >= i + 2) {
                assertArrayEquals(before[k], after[k], 0, "sample " + k + " with point " + i + " moved");
            }
        }
    }

    /** The curve through the points in reverse order is the same curve, traversed backwards. */
    @Property
    void reversedPointsGiveTheReversedCurve(@ForAll("clicks") double[][] points,
            @ForAll @IntRange(min = 1, max = 8) int perEdge,
            @ForAll @DoubleRange(min = 0, max = 1) double alpha) {
        double[][] reversed = new double[points.length][];
        for (int k = 0; k < points.length; k++) {
            reversed[k] = points[points.length - 1 - k];
        }
        double[][] forward = CatmullRom.sample(points, perEdge, alpha);
        double[][] backward = CatmullRom.sample(reversed, perEdge, alpha);
        for (int k = 0; k < forward.length; k++) {
            assertArrayEquals(forward[k], backward[forward.length - 1 - k], ROUND_OFF, "sample " + k);
        }
    }

    /** 2 to 12 points of integer pixels, no two consecutive ones equal. */
    @Provide
    Arbitrary<double[][]> clicks() {
        Arbitrary<double[]> point = Arbitraries.integers().between(0, 600).list().ofSize(2)
                .map(xy -> new double[] {xy.get(0), xy.get(1)});
        return point.list().ofMinSize(2).ofMaxSize(12)
                .filter(list -> {
                    for (int i = 1; i < list.size(); i++) {
                        if (java.util.Arrays.equals(list.get(i), list.get(i - 1))) {
                            return false;
                        }
                    }
                    return true;
                })
                .map(list -> list.toArray(new double[0][]));
    }
}
