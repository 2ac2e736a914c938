package lagrange;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.List;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.DoubleRange;
import net.jqwik.api.constraints.Size;
import net.jqwik.api.constraints.UniqueElements;

class NevillePropertiesTest {

    @Property
    void recursiveAndIterativeAgreeToTheLastBit(
            @ForAll @Size(min = 1, max = 10) @UniqueElements List<@DoubleRange(min = -1000, max = 1000) Double> nodes,
            @ForAll @Size(10) List<@DoubleRange(min = -1000, max = 1000) Double> values,
            @ForAll @DoubleRange(min = -1200, max = 1200) double t) {
        double[] ts = nodes.stream().mapToDouble(Double::doubleValue).toArray();
        double[] ps = values.stream().limit(ts.length).mapToDouble(Double::doubleValue).toArray();
        // both blend the same sub-polynomials with the same weights, in the same order
        assertEquals(Neville.recursive(ts, ps, t), Neville.iterative(ts, ps, t), 0);
    }

    @Property
    void interpolatesEveryNodeExactly(
            @ForAll @Size(min = 1, max = 10) @UniqueElements List<@DoubleRange(min = -1000, max = 1000) Double> nodes,
            @ForAll @Size(10) List<@DoubleRange(min = -1000, max = 1000) Double> values) {
        double[] ts = nodes.stream().mapToDouble(Double::doubleValue).toArray();
        double[] ps = values.stream().limit(ts.length).mapToDouble(Double::doubleValue).toArray();
        for (int k = 0; k < ts.length; k++) {
            assertEquals(ps[k], Neville.recursive(ts, ps, ts[k]), 0);
            assertEquals(ps[k], Neville.iterative(ts, ps, ts[k]), 0);
        }
    }
}
