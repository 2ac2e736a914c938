package lagrange.view;

import lagrange.draw.Canvas;
import lagrange.draw.Face;

/**
 * Every call passed on to another canvas but {@link #newLayer}: it offers none, so a view
 * draws each frame whole, what a layer would keep included; the pictures a layer must not change.
 */
class WholeCanvas extends DelegatingCanvas {

    WholeCanvas(Canvas drawn) {
        super(drawn);
    }

    @Override
    public int density() {
        return drawn.density();
    }

    @Override
    public void line(float x1, float y1, float x2, float y2) {
        drawn.line(x1, y1, x2, y2);
    }

    @Override
    public void ellipse(float x, float y, float width, float height) {
        drawn.ellipse(x, y, width, height);
    }

    @Override
    public void beginShape() {
        drawn.beginShape();
    }

    @Override
    public void vertex(float x, float y) {
        drawn.vertex(x, y);
    }

    @Override
    public void endShape(int mode) {
        drawn.endShape(mode);
    }

    @Override
    public void textFont(Face face) {
        drawn.textFont(face);
    }

    @Override
    public void textAlign(int horizontal, int vertical) {
        drawn.textAlign(horizontal, vertical);
    }

    @Override
    public void text(String text, float x, float y) {
        drawn.text(text, x, y);
    }

    @Override
    public void clip(float x, float y, float width, float height) {
        drawn.clip(x, y, width, height);
    }

    @Override
    public void noClip() {
        drawn.noClip();
    }

    @Override
    public void pushMatrix() {
        drawn.pushMatrix();
    }

    @Override
    public void popMatrix() {
        drawn.popMatrix();
    }

    @Override
    public void translate(float x, float y) {
        drawn.translate(x, y);
    }

    @Override
    public void scale(float factor) {
        drawn.scale(factor);
    }
}
