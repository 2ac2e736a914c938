package lagrange.sketch;

import processing.core.PGraphics;

/**
 * A panel of text that explains a drawing, drawable into any rectangle of the window: beside the
 * stage in a wide window, in a band of the square one. Its height follows from the width it gets.
 */
interface TextPanel {

    /** The height the panel needs when it is {@code width} wide (its text wraps to fit). */
    float height(PGraphics g, float width);

    /** Draws the panel into the rectangle (x, y, w, h): a background, then its lines, none past w. */
    void draw(PGraphics g, float x, float y, float w, float h);
}
