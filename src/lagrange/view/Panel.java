package lagrange.view;

import lagrange.draw.Canvas;

/**
 * Something that explains the drawing (the pyramid's table, the curves' legend, a caption, a
 * long message) and so belongs in the column beside or below the stage, never over it. A panel
 * is laid out for the width it is given, in column units.
 */
public interface Panel {

    /** The height the panel needs in a column {@code width} wide; it may set g's font to measure. */
    float height(Canvas g, float width);

    /** Draws the panel with its top left corner at (left, top), {@code width} wide. */
    void draw(Canvas g, float left, float top, float width);

    /**
     * How much of the panel, from its top, shows only whole lines of text in {@code room} units
     * of a column {@code width} wide, for a column too short for it: 0 where the panel shows
     * whole or not at all (a table, a legend), which is the default.
     */
    default float wholeLinesIn(Canvas g, float width, float room) {
        return 0;
    }

    /**
     * A smaller form of this panel that fits {@code room} units of a column {@code width} wide,
     * leaving out what it can best do without (the pyramid: rows far from the chosen level), for
     * a column too short for it whole; null where it has none, which is the default.
     */
    default Panel within(Canvas g, float width, float room) {
        return null;
    }

    /**
     * Whether this panel waits for ENTER to show Lagrange weights as its answer (a lesson page's
     * caption on practice 3 and 4): until then the column's other panels keep theirs back
     * ({@link #withoutWeights}), or the pyramid would give the answer away.
     */
    default boolean withholdsWeights() {
        return false;
    }

    /** This panel with any Lagrange weights it shows kept back, as long as a page's answer waits. */
    default Panel withoutWeights() {
        return this;
    }
}
