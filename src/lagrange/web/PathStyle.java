package lagrange.web;

import lagrange.draw.Canvas;

/**
 * How a shape is painted, as Processing keeps it between calls: the fill and the stroke (each a
 * colour, or none), the stroke's weight, cap and join. Processing's defaults: a white fill, a
 * black stroke one unit wide, round caps, mitred joins. It paints the context's current path.
 */
final class PathStyle {

    private int fill = 0xFFFFFFFF;
    private boolean filled = true;
    private int stroke = 0xFF000000;
    private boolean stroked = true;
    private float weight = 1;
    private String cap = "round";
    private String join = "miter";

    void fill(int colour) {
        fill = colour;
        filled = true;
    }

    void noFill() {
        filled = false;
    }

    int fillColour() {
        return fill;
    }

    void stroke(int colour) {
        stroke = colour;
        stroked = true;
    }

    void noStroke() {
        stroked = false;
    }

    boolean stroked() {
        return stroked;
    }

    void weight(float weight) {
        this.weight = weight;
    }

    /** Processing's SQUARE is the canvas's butt cap, its PROJECT the canvas's square one. */
    void cap(int cap) {
        this.cap = cap == Canvas.SQUARE ? "butt" : cap == Canvas.PROJECT ? "square" : "round";
    }

    void join(int join) {
        this.join = join == Canvas.BEVEL ? "bevel" : join == Canvas.ROUND ? "round" : "miter";
    }

    /** Fills the current path, if there is a fill, then strokes it, if there is a stroke. */
    void paint(ContextState state) {
        if (filled && CssColour.alpha(fill) > 0) {
            state.fillStyle(CssColour.of(fill));
            state.context().fill();
        }
        strokePath(state);
    }

    /** Strokes the current path, if there is a stroke (a line has no inside to fill). */
    void strokePath(ContextState state) {
        if (stroked && weight > 0 && CssColour.alpha(stroke) > 0) {
            state.strokeStyle(CssColour.of(stroke));
            state.lineWidth(weight);
            state.lineCap(cap);
            state.lineJoin(join);
            state.context().stroke();
        }
    }
}
