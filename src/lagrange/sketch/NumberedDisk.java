package lagrange.sketch;

import processing.core.PConstants;
import processing.core.PGraphics;

/**
 * A point the user placed, as both point modes show it: a white disk of diameter 20, numbered;
 * and the ring that marks the selected point in every mode.
 */
final class NumberedDisk {

    static final float DIAMETER = 20;
    static final int SELECTED_COLOUR = 0xFF1060FF;

    private NumberedDisk() {
    }

    /** The blue ring around a selected point whose disk has the given diameter. */
    static void ring(PGraphics g, double x, double y, double diameter) {
        g.noFill();
        g.stroke(SELECTED_COLOUR);
        g.strokeWeight(3);
        g.ellipse((float) x, (float) y, (float) diameter + 10, (float) diameter + 10);
    }

    /** Draws it; the font must be set. */
    static void draw(PGraphics g, double x, double y, int number) {
        g.stroke(0);
        g.strokeWeight(1.5f);
        g.fill(255);
        g.ellipse((float) x, (float) y, DIAMETER, DIAMETER);
        g.fill(0);
        g.textAlign(PConstants.CENTER, PConstants.CENTER);
        g.text(number, (float) x, (float) y - 1);
    }
}
