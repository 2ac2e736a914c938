package lagrange.view;

import lagrange.draw.Canvas;
import lagrange.draw.Picture;

/** A canvas that passes every call on to another: the base of test canvases that record some calls as they pass. */
abstract class DelegatingCanvas implements Canvas {

    /** Where the drawing goes, and what measures the texts. */
    final Canvas drawn;

    DelegatingCanvas(Canvas drawn) {
        this.drawn = drawn;
    }

    @Override
    public int width() {
        return drawn.width();
    }

    @Override
    public int height() {
        return drawn.height();
    }

    @Override
    public void background(int colour) {
        drawn.background(colour);
    }

    @Override
    public void fill(int colour) {
        drawn.fill(colour);
    }

    @Override
    public void noFill() {
        drawn.noFill();
    }

    @Override
    public void stroke(int colour) {
        drawn.stroke(colour);
    }

    @Override
    public void noStroke() {
        drawn.noStroke();
    }

    @Override
    public void strokeWeight(float weight) {
        drawn.strokeWeight(weight);
    }

    @Override
    public void strokeCap(int cap) {
        drawn.strokeCap(cap);
    }

    @Override
    public void strokeJoin(int join) {
        drawn.strokeJoin(join);
    }

    @Override
    public void rect(float x, float y, float width, float height) {
        drawn.rect(x, y, width, height);
    }

    @Override
    public void rect(float x, float y, float width, float height, float radius) {
        drawn.rect(x, y, width, height, radius);
    }

    @Override
    public void antialiasing(boolean on) {
        drawn.antialiasing(on);
    }

    @Override
    public void fill(int colour, int alpha) {
        drawn.fill(colour, alpha);
    }

    @Override
    public void fill(float red, float green, float blue, float alpha) {
        drawn.fill(red, green, blue, alpha);
    }

    @Override
    public float textWidth(String text) {
        return drawn.textWidth(text);
    }

    @Override
    public float textAscent() {
        return drawn.textAscent();
    }

    @Override
    public float textDescent() {
        return drawn.textDescent();
    }

    @Override
    public void image(Picture picture, float sx, float sy, float sw, float sh, float x, float y, float width,
            float height) {
        drawn.image(picture, sx, sy, sw, sh, x, y, width, height);
    }
}
