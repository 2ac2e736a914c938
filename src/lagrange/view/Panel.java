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
}
