package lagrange.view;

import lagrange.draw.Canvas;

/**
 * A point the user placed, as both point modes show it: a white disk of diameter 20, numbered;
 * the ring that marks the selected point in every mode; and a number readable on any fill.
 */
public final class NumberedDisk {

    public static final float DIAMETER = 20;
    public static final int SELECTED_COLOUR = 0xFF1060FF;
    /** Pixels the white halo around a label reaches past its letters. */
    private static final int HALO = 1;

    private NumberedDisk() {
    }

    /** The blue ring around a selected point whose disk has the given diameter. */
    public static void ring(Canvas g, double x, double y, double diameter) {
        g.noFill();
        g.stroke(SELECTED_COLOUR);
        g.strokeWeight(3);
        g.ellipse((float) x, (float) y, (float) diameter + 10, (float) diameter + 10);
    }

    /**
     * A number centred at (x, y), black on a white halo, readable on any fill beneath; the font
     * must be set.
     */
    public static void label(Canvas g, String text, double x, double y) {
        float cx = (float) x;
        float cy = (float) y - 1;
        g.textAlign(Canvas.CENTER, Canvas.CENTER);
        g.fill(255);
        for (int dx = -HALO; dx <= HALO; dx++) {
            for (int dy = -HALO; dy <= HALO; dy++) {
                g.text(text, cx + dx, cy + dy);
            }
        }
        g.fill(0);
        g.text(text, cx, cy);
    }

    /** Draws it; the font must be set. */
    public static void draw(Canvas g, double x, double y, int number) {
        g.stroke(0);
        g.strokeWeight(1.5f);
        g.fill(255);
        g.ellipse((float) x, (float) y, DIAMETER, DIAMETER);
        g.fill(0);
        g.textAlign(Canvas.CENTER, Canvas.CENTER);
        g.text(String.valueOf(number), (float) x, (float) y - 1);
    }
}
