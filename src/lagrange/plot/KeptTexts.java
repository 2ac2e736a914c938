package lagrange.plot;

import java.util.function.DoubleFunction;

/**
 * Numbers as text, each slot's text kept with the value it was written from and written again
 * only when that value changes. While one point is dragged, only the pyramid's entries that
 * blend it change; the others, and every blend weight s while t* and the nodes stay, would
 * otherwise be formatted afresh at each refresh, and formatting (exact BigDecimal arithmetic,
 * small fractions tried up to sixty-fourths) costs a frame of the compiled page more than
 * computing the whole tableau.
 *
 * <p>A value is compared by its bits ({@link Double#doubleToRawLongBits}), not with {@code ==}:
 * -0.0 and 0.0 are different values to a formatter, and NaN equals itself. The text is therefore
 * always exactly what {@code format} gives for the value asked about.
 */
final class KeptTexts {

    private final DoubleFunction<String> format;
    private long[] bits = new long[0];
    private String[] texts = new String[0];
    /** Per slot, whether its last text was the kept one: its value was the one before. */
    private boolean[] kept = new boolean[0];
    /** How many texts the last refresh wrote afresh: tests check that a drag writes only those that changed. */
    private int written;

    /** Texts made by {@code format}, which must give the same text whenever given the same value. */
    KeptTexts(DoubleFunction<String> format) {
        this.format = format;
    }

    /** Makes room for {@code slots} texts, forgetting those kept when the number of slots changed. */
    void slots(int slots) {
        written = 0;
        if (slots != texts.length) {
            bits = new long[slots];
            texts = new String[slots];
            kept = new boolean[slots];
        }
    }

    /** The text of {@code value} for {@code slot}: the kept one when the value is the one it was written from. */
    String text(int slot, double value) {
        long valueBits = Double.doubleToRawLongBits(value);
        kept[slot] = texts[slot] != null && bits[slot] == valueBits;
        if (!kept[slot]) {
            texts[slot] = format.apply(value);
            bits[slot] = valueBits;
            written++;
        }
        return texts[slot];
    }

    /**
     * Whether the last {@link #text} of {@code slot} gave the text kept from the call before, its
     * value unchanged: what a view may keep drawn from frame to frame. False for a slot not asked
     * about since {@link #slots} made room.
     */
    boolean kept(int slot) {
        return kept[slot];
    }

    /** Whether the last text of each of the first {@code count} slots was kept. */
    boolean allKept(int count) {
        for (int slot = 0; slot < count; slot++) {
            if (!kept[slot]) {
                return false;
            }
        }
        return true;
    }

    /** Texts formatted afresh since {@link #slots} was last called. */
    int written() {
        return written;
    }
}
