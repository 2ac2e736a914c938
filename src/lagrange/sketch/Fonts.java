package lagrange.sketch;

import java.awt.Font;
import processing.core.PFont;

/**
 * The sketch's text faces, made once from Java's logical sans-serif font, smooth at any size.
 * Made from AWT fonts directly, not by createFont(), so that offscreen tests need no running sketch.
 */
public final class Fonts {

    /** The body text's size in stage units. */
    static final int BODY = 14;

    /**
     * The body text, on the stage and in the column: 14 units, so that on a 1920 x 1080 projector
     * (1.8 pixels a unit with {@code --present}) it is 25 pixels high, above the 24 a hall needs.
     */
    public final PFont text = new PFont(new Font(Font.SANS_SERIF, Font.PLAIN, BODY), true);
    public final PFont heading = new PFont(new Font(Font.SANS_SERIF, Font.BOLD, 16), true);
    /** The lecture's code, fixed width so that its indentation stays: 11 units, 20 pixels projected. */
    public final PFont code = new PFont(new Font(Font.MONOSPACED, Font.PLAIN, 11), true);
    /** For the few words in the picture's box, which is 61 pixels wide. */
    final PFont small = new PFont(new Font(Font.SANS_SERIF, Font.PLAIN, 10), true);
}
