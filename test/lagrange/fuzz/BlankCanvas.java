package lagrange.fuzz;

import lagrange.draw.Canvas;
import lagrange.draw.Face;
import lagrange.draw.Picture;
import lagrange.window.Layout;

/**
 * A canvas that draws nothing and allocates nothing, so that a fuzz target can hold a file's
 * first frame to the budget: the views compute what they show (the curves, the pyramid, the
 * polynomial of the samples) when they draw, not when a file is read. It is the stage's size and
 * measures a text at 7 units a character; every call costs next to nothing, so that what the
 * budget counts is the views' and the models' own.
 */
final class BlankCanvas implements Canvas {

    private static final float CHARACTER_WIDTH = 7;
    private static final float ASCENT = 11;
    private static final float DESCENT = 3;

    @Override
    public int width() {
        return Layout.STAGE;
    }

    @Override
    public int height() {
        return Layout.STAGE;
    }

    @Override
    public float textWidth(String text) {
        return CHARACTER_WIDTH * text.length();
    }

    @Override
    public float textAscent() {
        return ASCENT;
    }

    @Override
    public float textDescent() {
        return DESCENT;
    }

    // what draws, draws nothing

    @Override
    public void background(int colour) {
    }

    @Override
    public void fill(int colour) {
    }

    @Override
    public void noFill() {
    }

    @Override
    public void stroke(int colour) {
    }

    @Override
    public void noStroke() {
    }

    @Override
    public void strokeWeight(float weight) {
    }

    @Override
    public void strokeCap(int cap) {
    }

    @Override
    public void strokeJoin(int join) {
    }

    @Override
    public void line(float x1, float y1, float x2, float y2) {
    }

    @Override
    public void rect(float x, float y, float width, float height) {
    }

    @Override
    public void ellipse(float x, float y, float width, float height) {
    }

    @Override
    public void beginShape() {
    }

    @Override
    public void vertex(float x, float y) {
    }

    @Override
    public void endShape(int mode) {
    }

    @Override
    public void textFont(Face face) {
    }

    @Override
    public void textAlign(int horizontal, int vertical) {
    }

    @Override
    public void text(String text, float x, float y) {
    }

    @Override
    public void clip(float x, float y, float width, float height) {
    }

    @Override
    public void noClip() {
    }

    @Override
    public void pushMatrix() {
    }

    @Override
    public void popMatrix() {
    }

    @Override
    public void translate(float x, float y) {
    }

    @Override
    public void scale(float factor) {
    }

    @Override
    public void image(Picture picture, float sx, float sy, float sw, float sh, float x, float y, float width,
            float height) {
    }
}
