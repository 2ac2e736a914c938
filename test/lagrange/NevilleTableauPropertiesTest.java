package lagrange;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.List;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.DoubleRange;
import net.jqwik.api.constraints.Size;
import net.jqwik.api.constraints.UniqueElements;

class NevilleTableauPropertiesTest {

    @Property
    void theApexIsIterativeAndRecursiveToTheLastBit(
            @ForAll @Size(min = 1, max = 10) @UniqueElements List<@DoubleRange(min = -1000, max = 1000) Double> nodes,
            @ForAll @Size(10) List<@DoubleRange(min = -1000, max = 1000) Double> values,
            @ForAll @DoubleRange(min = -1200, max = 1200) double t) {
        double[] ts = nodes.stream().mapToDouble(Double::doubleValue).toArray();
        double[] ps = values.stream().limit(ts.length).mapToDouble(Double::doubleValue).toArray();
        double[][] tableau = Neville.tableau(ts, ps, t);
        assertEquals(Neville.iterative(ts, ps, t), tableau[ts.length - 1][0], 0);
        assertEquals(Neville.recursive(ts, ps, t), tableau[ts.length - 1][0], 0);
    }

    @Property
    void everyEntryIsTheApexOfItsRunsOwnTableau(
            @ForAll @Size(min = 1, max = 8) @UniqueElements List<@DoubleRange(min = -1000, max = 1000) Double> nodes,
            @ForAll @Size(8) List<@DoubleRange(min = -1000, max = 1000) Double> values,
            @ForAll @DoubleRange(min = -1200, max = 1200) double t) {
        double[] ts = nodes.stream().mapToDouble(Double::doubleValue).toArray();
        double[] ps = values.stream().limit(ts.length).mapToDouble(Double::doubleValue).toArray();
        double[][] tableau = Neville.tableau(ts, ps, t);
        for (int j = 0; j < ts.length; j++) {
            for (int i = 0; i + j < ts.length; i++) {
                double[] runTs = java.util.Arrays.copyOfRange(ts, i, i + j + 1);
                double[] runPs = java.util.Arrays.copyOfRange(ps, i, i + j + 1);
                // the same blends of the same numbers: the polynomial through constraints i..i+j
                assertEquals(Neville.iterative(runTs, runPs, t), tableau[j][i], 0, "tableau[" + j + "][" + i + "]");
            }
        }
    }
}
