package lagrange.draw;

import java.util.function.Consumer;

/**
 * What the views draw on: the calls they make, in Processing's own words, so that a view reads
 * as a Processing sketch does, and draws the same on every surface (the window through
 * Processing, an SVG file, the browser's canvas). No Processing and no AWT: a surface adapts it.
 *
 * <p>Units: the canvas's own, as the current transform maps them ({@link #translate},
 * {@link #scale}); at the identity one unit is one logical pixel of the surface, y down.
 * Colours are Processing's: an int with an alpha byte is ARGB, one from 0 to 255 without one a
 * grey level ({@link #argb}). Cost: every call is O(1) on the surface but a text's (its
 * length), a shape's (its vertices) and a {@link Layer}'s first copy (its drawing).
 */
public interface Canvas {

    int LEFT = 37;
    int RIGHT = 39;
    int CENTER = 3;
    int TOP = 101;
    int BOTTOM = 102;
    int BASELINE = 0;
    /** Stroke caps and joins, with Processing's values. */
    int SQUARE = 1;
    int ROUND = 2;
    int PROJECT = 4;
    int MITER = 8;
    int BEVEL = 32;
    /** {@link #endShape(int)}: join the last vertex to the first. */
    int CLOSE = 2;

    /** The surface's width and height at the identity transform, in logical pixels. */
    int width();

    int height();

    /** Physical pixels per logical pixel (2 on a high-density screen). */
    default int density() {
        return 1;
    }

    /** Fills the whole surface with {@code colour}, whatever the transform and clip. */
    void background(int colour);

    void fill(int colour);

    /** A grey level or colour ({@link #argb}) with alpha 0..255 in place of its own. */
    default void fill(int colour, int alpha) {
        fill(argb(colour) & 0x00FFFFFF | (alpha & 0xFF) << 24);
    }

    /**
     * The colour of red, green and blue from 0 to 255, and alpha, as Processing makes it: each
     * clamped to 0..255 and truncated to a whole level.
     */
    default void fill(float red, float green, float blue, float alpha) {
        fill(level(alpha) << 24 | level(red) << 16 | level(green) << 8 | level(blue));
    }

    /** A level 0..255 as Processing takes it from a float: clamped, then 255 times its fraction, truncated. */
    private static int level(float value) {
        float fraction = Math.max(0, Math.min(255, value)) / 255f;
        return (int) (255 * fraction);
    }

    void noFill();

    void stroke(int colour);

    void noStroke();

    /**
     * Whether lines are antialiased (the default) or drawn aliased, which a surface may do
     * faster: for faint hairlines, where the steps hardly show. A surface may ignore it.
     */
    default void antialiasing(boolean on) {
    }

    /** The stroke's width in canvas units. */
    void strokeWeight(float weight);

    /** {@link #ROUND} (the default), {@link #SQUARE} or {@link #PROJECT}. */
    void strokeCap(int cap);

    /** {@link #MITER} (the default), {@link #BEVEL} or {@link #ROUND}. */
    void strokeJoin(int join);

    void line(float x1, float y1, float x2, float y2);

    /** The rectangle from corner (x, y), {@code width} by {@code height}. */
    void rect(float x, float y, float width, float height);

    /**
     * The rectangle with its corners rounded to {@code radius}; by default as a polygon of
     * quarter circles, eight chords each, which a surface may draw natively.
     */
    default void rect(float x, float y, float width, float height, float radius) {
        float r = Math.max(0, Math.min(radius, Math.min(width, height) / 2));
        float[][] centres = {{x + width - r, y + r}, {x + width - r, y + height - r}, {x + r, y + height - r}, {x + r, y + r}};
        beginShape();
        for (int corner = 0; corner < 4; corner++) {
            for (int step = 0; step <= 8; step++) {
                double angle = Math.PI / 2 * (corner - 1 + step / 8.0);
                vertex(centres[corner][0] + r * (float) Math.cos(angle), centres[corner][1] + r * (float) Math.sin(angle));
            }
        }
        endShape(CLOSE);
    }

    /** The ellipse centred at (x, y), {@code width} by {@code height}. */
    void ellipse(float x, float y, float width, float height);

    /** Starts a polyline or polygon; the vertices follow, then {@link #endShape}. */
    void beginShape();

    void vertex(float x, float y);

    /** Ends an open polyline, stroked (and filled, as a polygon, if a fill is set). */
    default void endShape() {
        endShape(0);
    }

    /** {@link #CLOSE} closes it. */
    void endShape(int mode);

    /** The face of the texts that follow, and of {@link #textWidth}. */
    void textFont(Face face);

    /** Where (x, y) of {@link #text} lies: {@link #LEFT}, {@link #CENTER}, {@link #RIGHT}; {@link #TOP}, {@link #CENTER}, {@link #BASELINE}, {@link #BOTTOM}. */
    void textAlign(int horizontal, int vertical);

    /** One line of text in the fill colour, placed at (x, y) as {@link #textAlign} says. */
    void text(String text, float x, float y);

    /** The text's advance in the current face, in canvas units, fractional. */
    float textWidth(String text);

    /** How far the current face rises above the baseline, in canvas units. */
    float textAscent();

    /** How far it reaches below. */
    float textDescent();

    /** Clips what follows to the rectangle, in the current transform; replaces any clip before. */
    void clip(float x, float y, float width, float height);

    void noClip();

    /** Saves the transform, which {@link #popMatrix} brings back. */
    void pushMatrix();

    void popMatrix();

    void translate(float x, float y);

    void scale(float factor);

    /**
     * The part (sx, sy, sw, sh) of the picture, in its pixels, drawn into the box (x, y, width,
     * height), scaled to it.
     */
    void image(Picture picture, float sx, float sy, float sw, float sh, float x, float y, float width, float height);

    /**
     * A new offscreen layer of this surface, or {@link Layer#NONE} where copying cannot give the
     * same pixels as drawing (then a view draws directly).
     */
    default Layer newLayer() {
        return Layer.NONE;
    }

    /**
     * A part of the canvas drawn once into an offscreen picture at the surface's resolution and
     * copied each frame, a blit: what a drag leaves still.
     */
    interface Layer {

        /** The layer of a surface that cannot copy: it copies nothing. */
        Layer NONE = (canvas, x, y, width, height, stale, still) -> false;

        /**
         * Copies onto {@code canvas} the rectangle from (x, y), {@code width} by {@code height}
         * in its current units, as {@code still} draws it there (in those units, on the
         * surface's white ground), drawing it again first when {@code stale} or when the
         * rectangle lies elsewhere on the surface since the last copy. Returns false, having
         * drawn nothing, where a copy would not be the same pixels (a rotated, stretched or
         * denser transform, another surface).
         */
        boolean copy(Canvas canvas, float x, float y, float width, float height, boolean stale, Consumer<Canvas> still);
    }

    /**
     * Processing's reading of an int colour: one with an alpha byte is ARGB as it is; one from 0
     * to 255 without one is that grey, opaque; any other without one is opaque RGB.
     */
    static int argb(int colour) {
        if ((colour & 0xFF000000) != 0) {
            return colour;
        }
        if (colour >= 0 && colour <= 255) {
            return 0xFF000000 | colour << 16 | colour << 8 | colour;
        }
        return 0xFF000000 | colour;
    }
}
