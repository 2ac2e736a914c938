package lagrange.sketch;

import processing.core.PApplet;
import processing.core.PFont;

/** The sketch's two text sizes, made once: Java's sans-serif face, smooth at any size. */
final class Fonts {

    final PFont text;
    final PFont heading;

    Fonts(PApplet applet) {
        text = applet.createFont("SansSerif", 13, true);
        heading = applet.createFont("SansSerif.bold", 16, true);
    }
}
