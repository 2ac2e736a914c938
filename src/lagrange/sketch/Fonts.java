package lagrange.sketch;

import java.awt.Font;
import processing.core.PFont;

/**
 * The sketch's text faces, made once from Java's logical sans-serif font, smooth at any size.
 * Made from AWT fonts directly, not by createFont(), so that offscreen tests need no running sketch.
 */
final class Fonts {

    final PFont text = new PFont(new Font(Font.SANS_SERIF, Font.PLAIN, 13), true);
    final PFont heading = new PFont(new Font(Font.SANS_SERIF, Font.BOLD, 16), true);
    /**
     * The column's body text (captions, messages, the legend): a point larger than the stage's,
     * so that a lesson's caption on a 1920 x 1080 projector (1.8 pixels a unit) is 25 pixels high.
     */
    final PFont column = new PFont(new Font(Font.SANS_SERIF, Font.PLAIN, 14), true);
    /** For the few words in the picture's box, which is 61 pixels wide. */
    final PFont small = new PFont(new Font(Font.SANS_SERIF, Font.PLAIN, 10), true);
}
