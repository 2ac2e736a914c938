package lagrange.sketch;

import processing.awt.PGraphicsJava2D;
import processing.core.PApplet;
import processing.core.PGraphics;

/** Draws a view into an offscreen Java2D canvas of the window's size: no display is needed. */
final class Offscreen {

    static final PApplet APPLET = new PApplet();
    static final Fonts FONTS = new Fonts();

    private Offscreen() {
    }

    /** The view drawn on white, as the window draws it before the header; pixels loaded. */
    static PGraphics render(View view) {
        PGraphicsJava2D g = new PGraphicsJava2D();
        g.setParent(APPLET);
        g.setPrimary(false);
        g.setSize(Sketch.SIZE, Sketch.SIZE);
        g.beginDraw();
        g.background(255);
        view.draw(g);
        g.endDraw();
        g.loadPixels();
        return g;
    }

    static int pixel(PGraphics g, int x, int y) {
        return g.pixels[y * g.width + x];
    }

    static boolean near(PGraphics g, int x, int y, int radius, int colour) {
        return Pixels.near((px, py) -> pixel(g, px, py), g.width, g.height, x, y, radius, colour);
    }
}
