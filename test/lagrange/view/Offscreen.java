package lagrange.view;

import lagrange.sketch.Pixels;
import lagrange.window.Layout;
import lagrange.draw.Canvas;
import lagrange.sketch.ProcessingCanvas;
import processing.awt.PGraphicsJava2D;
import processing.core.PApplet;
import processing.core.PGraphics;

/** Draws a view into an offscreen Java2D canvas of the window's size: no display is needed. */
public final class Offscreen {

    /** An applet that never runs, for its loaders and as the parent of offscreen graphics. */
    public static final PApplet APPLET = notRunningApplet();
    /** Each offscreen graphics' canvas, one a graphics, so that its layers last as the window's do. */
    private static final java.util.Map<PGraphics, Canvas> CANVASES = new java.util.WeakHashMap<>();
    public static final Fonts FONTS = new Fonts();

    private Offscreen() {
    }

    /**
     * Processing sets the sketch path only when a sketch starts, and its loaders refuse to work
     * before; the path is set here the way the start sets it, to the working directory.
     */
    private static PApplet notRunningApplet() {
        PApplet applet = new PApplet();
        try {
            java.lang.reflect.Field sketchPath = PApplet.class.getDeclaredField("sketchPath");
            sketchPath.setAccessible(true);
            sketchPath.set(applet, System.getProperty("user.dir"));
        } catch (ReflectiveOperationException e) {
            throw new IllegalStateException("Processing's PApplet has no sketchPath field to set", e);
        }
        return applet;
    }

    /** The project's canvas on an offscreen graphics, the same one each time. */
    public static synchronized Canvas on(PGraphics g) {
        return CANVASES.computeIfAbsent(g, ProcessingCanvas::new);
    }

    /** An offscreen canvas of the window's size, not yet begun. */
    public static PGraphicsJava2D canvas() {
        PGraphicsJava2D g = new PGraphicsJava2D();
        g.setParent(APPLET);
        g.setPrimary(false);
        g.setSize(Layout.STAGE, Layout.STAGE);
        return g;
    }

    /** The view drawn on white, as the window draws it before the header; pixels loaded. */
    public static PGraphics render(View view) {
        PGraphicsJava2D g = canvas();
        g.beginDraw();
        g.background(255);
        view.draw(Offscreen.on(g));
        g.endDraw();
        g.loadPixels();
        return g;
    }

    /** The header of the shipped data/, as the window shows it. */
    public static final Header HEADER = new Header(new java.io.File("data"), FONTS);

    /** A whole frame of a window {@code width} x {@code height}, as the sketch draws it, with no message; pixels loaded. */
    public static PGraphics frame(View view, int width, int height) {
        return frame(view, width, height, "", java.util.List.of());
    }

    /** A whole frame with these messages and lesson panels; pixels loaded. */
    public static PGraphics frame(View view, int width, int height, String messages, java.util.List<Panel> lesson) {
        PGraphicsJava2D g = new PGraphicsJava2D();
        g.setParent(APPLET);
        g.setPrimary(false);
        g.setSize(width, height);
        Frame frame = new Frame(HEADER, FONTS);
        Frame.Content content = new Frame.Content(view, 0, 3, messages, lesson);
        g.beginDraw();
        frame.draw(Offscreen.on(g), frame.layout(Offscreen.on(g), content), content);
        g.endDraw();
        g.loadPixels();
        return g;
    }

    /** The layout that {@link #frame} draws for this view and window. */
    public static lagrange.window.Layout layout(View view, int width, int height) {
        PGraphicsJava2D g = new PGraphicsJava2D();
        g.setParent(APPLET);
        g.setPrimary(false);
        g.setSize(width, height);
        g.beginDraw();
        lagrange.window.Layout layout = new Frame(HEADER, FONTS).layout(Offscreen.on(g),
                new Frame.Content(view, 0, 3, "", java.util.List.of()));
        g.endDraw();
        return layout;
    }

    public static int pixel(PGraphics g, int x, int y) {
        return g.pixels[y * g.width + x];
    }

    public static boolean near(PGraphics g, int x, int y, int radius, int colour) {
        return Pixels.near((px, py) -> pixel(g, px, py), g.width, g.height, x, y, radius, colour,
                Pixels.LOSSLESS_TOLERANCE);
    }
}
