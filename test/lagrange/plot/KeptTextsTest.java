package lagrange.plot;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

/** A slot's kept text is the text formatting afresh gives, and is written again whenever its value changes. */
class KeptTextsTest {

    /** ShortNumbers.decimal, counting its calls. */
    private final List<Double> formatted = new ArrayList<>();
    private final KeptTexts texts = new KeptTexts(v -> {
        formatted.add(v);
        return ShortNumbers.decimal(v);
    });

    @Test
    void anUnchangedValueKeepsItsTextAndIsNotFormattedAgain() {
        texts.slots(3);
        String first = texts.text(1, 2.0 / 3);
        texts.slots(3);
        assertSame(first, texts.text(1, 2.0 / 3));
        assertEquals(List.of(2.0 / 3), formatted, "formatted once");
        assertTrue(texts.kept(1));
        assertEquals(0, texts.written());
    }

    @Test
    void aChangedValueIsFormattedAfresh() {
        texts.slots(2);
        assertEquals("0.6667", texts.text(0, 2.0 / 3));
        texts.slots(2);
        // a stale cache would say 0.6667 again
        assertEquals("0.6668", texts.text(0, 0.6668));
        assertFalse(texts.kept(0));
        assertEquals(1, texts.written());
        texts.slots(2);
        assertEquals("0.6667", texts.text(0, 2.0 / 3), "and back");
    }

    @Test
    void valuesOneUlpApartAreDifferentValues() {
        texts.slots(1);
        double v = 250.04999999999998; // written "250"; the next double up, 250.05000000000001, "250.1"
        String below = texts.text(0, v);
        texts.slots(1);
        assertEquals(ShortNumbers.decimal(Math.nextUp(v)), texts.text(0, Math.nextUp(v)));
        assertEquals(2, formatted.size(), below + " not reused for the next double");
    }

    @Test
    void minusZeroAndZeroAreTwoValuesAndNaNIsOne() {
        KeptTexts signed = new KeptTexts(Double::toString);
        signed.slots(1);
        assertEquals("0.0", signed.text(0, 0.0));
        assertEquals("-0.0", signed.text(0, -0.0), "compared by bits: 0.0 == -0.0 would keep \"0.0\"");
        assertEquals("NaN", signed.text(0, Double.NaN));
        assertEquals("NaN", signed.text(0, Double.NaN));
        assertTrue(signed.kept(0), "NaN is the value it was (NaN != NaN would format it again)");
    }

    @Test
    void eachSlotKeepsItsOwnText() {
        texts.slots(2);
        texts.text(0, 1.5);
        texts.text(1, 300);
        texts.slots(2);
        assertEquals("300", texts.text(1, 300));
        assertEquals("1.5", texts.text(0, 1.5));
        assertEquals("2.5", texts.text(1, 2.5));
        assertTrue(texts.kept(0));
        assertFalse(texts.kept(1));
        assertFalse(texts.allKept(2));
        assertTrue(texts.allKept(1));
    }

    @Test
    void anotherNumberOfSlotsForgetsEveryText() {
        texts.slots(2);
        texts.text(0, 1.5);
        texts.slots(3);
        assertEquals("1.5", texts.text(0, 1.5));
        assertFalse(texts.kept(0));
        assertEquals(2, formatted.size());
        assertFalse(texts.kept(2), "a slot not asked about is not kept");
    }
}
