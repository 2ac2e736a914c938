package lagrange.view;

import lagrange.draw.Canvas;
import lagrange.draw.Face;
import lagrange.draw.Picture;

/**
 * A canvas that passes every call on to another but {@link Canvas#newLayer}, which it leaves to
 * the interface's default (no layer): the base of test canvases that record some calls as they pass.
 */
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
