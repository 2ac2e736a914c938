package lagrange.draw;

import static lagrange.draw.SvgText.escape;
import static lagrange.draw.SvgText.n;
import static lagrange.draw.SvgText.paint;

import java.util.ArrayDeque;
import java.util.Deque;

/**
 * The canvas as an SVG file: the frame the window shows, at its size, as vector shapes, with
 * its texts as {@code <text>} in the same faces, so that a printout is sharp at any size. Texts
 * are measured by the surface the frame was laid out on ({@code metrics}), so that every line
 * breaks and aligns where the window's does. It copies no layer: what a layer holds is drawn.
 * Cost: O(1) text per call, the file grows with every shape.
 */
public final class SvgCanvas implements Canvas {

    private final int width;
    private final int height;
    private final Canvas metrics;
    private final StringBuilder body = new StringBuilder();
    private final Deque<float[]> saved = new ArrayDeque<>();
    /** The transform: a uniform scale, then a move, as the views make it. */
    private float scale = 1;
    private float dx;
    private float dy;
    private Integer fill = 0xFFFFFFFF;
    private Integer stroke = 0xFF000000;
    private float weight = 1;
    private String cap = "round";
    private String join = "miter";
    private Face face;
    private int alignX = LEFT;
    private int alignY = BASELINE;
    private int clips;
    private boolean clipped;
    private final StringBuilder shape = new StringBuilder();

    public SvgCanvas(int width, int height, Canvas metrics) {
        this.width = width;
        this.height = height;
        this.metrics = metrics;
    }

    /** The whole file. */
    public String svg() {
        return "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" + width + "\" height=\"" + height
                + "\" viewBox=\"0 0 " + width + " " + height + "\">\n" + body + (clipped ? "</g>\n" : "") + "</svg>\n";
    }

    @Override
    public int width() {
        return width;
    }

    @Override
    public int height() {
        return height;
    }

    private float x(float x) {
        return x * scale + dx;
    }

    private float y(float y) {
        return y * scale + dy;
    }

    private String strokeAttributes() {
        return paint("stroke", stroke) + (stroke == null ? "" : " stroke-width=\"" + n(weight * scale)
                + "\" stroke-linecap=\"" + cap + "\" stroke-linejoin=\"" + join + "\"");
    }

    @Override
    public void background(int colour) {
        body.append("<rect x=\"0\" y=\"0\" width=\"").append(width).append("\" height=\"").append(height).append("\"")
                .append(paint("fill", colour)).append("/>\n");
    }

    @Override
    public void fill(int colour) {
        fill = colour;
    }

    @Override
    public void noFill() {
        fill = null;
    }

    @Override
    public void stroke(int colour) {
        stroke = colour;
    }

    @Override
    public void noStroke() {
        stroke = null;
    }

    @Override
    public void strokeWeight(float weight) {
        this.weight = weight;
    }

    @Override
    public void strokeCap(int cap) {
        this.cap = cap == SQUARE ? "butt" : cap == PROJECT ? "square" : "round";
    }

    @Override
    public void strokeJoin(int join) {
        this.join = join == BEVEL ? "bevel" : join == ROUND ? "round" : "miter";
    }

    @Override
    public void line(float x1, float y1, float x2, float y2) {
        if (stroke != null) {
            body.append("<line x1=\"").append(n(x(x1))).append("\" y1=\"").append(n(y(y1))).append("\" x2=\"").append(n(x(x2)))
                    .append("\" y2=\"").append(n(y(y2))).append("\"").append(strokeAttributes()).append("/>\n");
        }
    }

    @Override
    public void rect(float x, float y, float w, float h) {
        body.append("<rect x=\"").append(n(x(x))).append("\" y=\"").append(n(y(y))).append("\" width=\"").append(n(w * scale))
                .append("\" height=\"").append(n(h * scale)).append("\"").append(paint("fill", fill)).append(strokeAttributes()).append("/>\n");
    }

    @Override
    public void ellipse(float x, float y, float w, float h) {
        body.append("<ellipse cx=\"").append(n(x(x))).append("\" cy=\"").append(n(y(y))).append("\" rx=\"").append(n(w * scale / 2))
                .append("\" ry=\"").append(n(h * scale / 2)).append("\"").append(paint("fill", fill)).append(strokeAttributes()).append("/>\n");
    }

    @Override
    public void beginShape() {
        shape.setLength(0);
    }

    @Override
    public void vertex(float x, float y) {
        shape.append(shape.length() == 0 ? "" : " ").append(n(x(x))).append(',').append(n(y(y)));
    }

    @Override
    public void endShape(int mode) {
        body.append(mode == CLOSE ? "<polygon" : "<polyline").append(" points=\"").append(shape).append("\"")
                .append(paint("fill", fill)).append(strokeAttributes()).append("/>\n");
        shape.setLength(0);
    }

    @Override
    public void textFont(Face face) {
        this.face = face;
        metrics.textFont(face);
    }

    @Override
    public void textAlign(int horizontal, int vertical) {
        alignX = horizontal;
        alignY = vertical;
        metrics.textAlign(horizontal, vertical);
    }

    /** One line at (x, y) placed as Processing places it: the baseline moved by the ascent or descent. */
    @Override
    public void text(String text, float x, float y) {
        float baseline = alignY == CENTER ? y + textAscent() / 2 : alignY == TOP ? y + textAscent()
                : alignY == BOTTOM ? y - textDescent() : y;
        String anchor = alignX == CENTER ? "middle" : alignX == RIGHT ? "end" : "start";
        body.append("<text x=\"").append(n(x(x))).append("\" y=\"").append(n(y(baseline))).append("\" font-family=\"")
                .append(face.family()).append(", sans-serif\" font-size=\"").append(n(face.size() * scale)).append("\"")
                .append(face.bold() ? " font-weight=\"bold\"" : "").append(" text-anchor=\"").append(anchor)
                .append("\" xml:space=\"preserve\"").append(paint("fill", fill)).append(">").append(escape(text)).append("</text>\n");
    }

    @Override
    public float textWidth(String text) {
        return metrics.textWidth(text);
    }

    @Override
    public float textAscent() {
        return metrics.textAscent();
    }

    @Override
    public float textDescent() {
        return metrics.textDescent();
    }

    @Override
    public void clip(float x, float y, float w, float h) {
        noClip();
        String id = "clip" + ++clips;
        body.append("<clipPath id=\"").append(id).append("\"><rect x=\"").append(n(x(x))).append("\" y=\"").append(n(y(y)))
                .append("\" width=\"").append(n(w * scale)).append("\" height=\"").append(n(h * scale)).append("\"/></clipPath>\n")
                .append("<g clip-path=\"url(#").append(id).append(")\">\n");
        clipped = true;
    }

    @Override
    public void noClip() {
        if (clipped) {
            body.append("</g>\n");
            clipped = false;
        }
    }

    @Override
    public void pushMatrix() {
        saved.push(new float[] {scale, dx, dy});
    }

    @Override
    public void popMatrix() {
        float[] transform = saved.pop();
        scale = transform[0];
        dx = transform[1];
        dy = transform[2];
    }

    @Override
    public void translate(float x, float y) {
        dx += x * scale;
        dy += y * scale;
    }

    @Override
    public void scale(float factor) {
        scale *= factor;
    }

    @Override
    public void image(Picture picture, float sx, float sy, float sw, float sh, float x, float y, float w, float h) {
        body.append("<svg x=\"").append(n(x(x))).append("\" y=\"").append(n(y(y))).append("\" width=\"").append(n(w * scale))
                .append("\" height=\"").append(n(h * scale)).append("\" viewBox=\"").append(n(sx)).append(' ').append(n(sy))
                .append(' ').append(n(sw)).append(' ').append(n(sh)).append("\" preserveAspectRatio=\"none\"><image width=\"")
                .append(picture.width()).append("\" height=\"").append(picture.height()).append("\" href=\"")
                .append(picture.dataUrl()).append("\"/></svg>\n");
    }
}
