package lagrange.web;

import lagrange.Neville;
import lagrange.draw.Canvas;
import lagrange.draw.Face;
import lagrange.draw.Picture;

/**
 * The lecture's own Part A solution, drawn as its code draws it on a 600 x 600 window: a white
 * ground, the author's face at the top right at half its size, the title, the name and the help
 * line, the polynomial through the five constraints as a 600-vertex polyline by the iterative
 * Neville (green), and the five disks with their numbers. A press selects the constraint nearest
 * in t and a drag moves it, as the lecture's mousePressed and mouseDragged do. It is the
 * reference frame benchmarks measure every mode against, and what proves the browser's chain
 * (canvas, text, picture, pointer) without the sketch.
 */
public final class ReferenceScene {

    public static final int SIZE = 600;
    private static final String TITLE = "CS3451 Fall 2011, Project 1";
    private static final String NAME = "Jarek Rossignac";
    private static final String HELP = "press ('0','1'...) + click&drag to move selected point, press 'p' to snap a picture";
    /** Processing's default face: 12 pixels of sans serif. */
    private static final Face TEXT = new Face(Face.SANS, false, 12);
    private static final int DISK = 20;
    private static final int GREEN = 0xFF00FF00;

    private final double[] ts = {10, 100, 200, 400, 590};
    private final double[] ys = {500, 300, 200, 400, 300};
    private int selected;
    private double lastX;
    private double lastY;

    /** The constraint (t, y) of point i. */
    public double t(int i) {
        return ts[i];
    }

    public double y(int i) {
        return ys[i];
    }

    /** Selects the constraint nearest in t to the press, as the lecture's extra credit does. */
    public void press(double x, double y) {
        selected = 0;
        for (int i = 0; i < ts.length; i++) {
            if (Math.abs(x - ts[i]) < Math.abs(x - ts[selected])) {
                selected = i;
            }
        }
        lastX = x;
        lastY = y;
    }

    /** Moves the selected constraint by the pointer's move since the last event. */
    public void drag(double x, double y) {
        ts[selected] += x - lastX;
        ys[selected] += y - lastY;
        lastX = x;
        lastY = y;
    }

    private boolean distinct() {
        for (int i = 0; i < ts.length; i++) {
            for (int j = i + 1; j < ts.length; j++) {
                if (ts[i] == ts[j]) {
                    return false;
                }
            }
        }
        return true;
    }

    /** Draws the frame in the canvas's current units, the window's 600 x 600. */
    public void draw(Canvas canvas, Picture face) {
        canvas.background(255);
        if (face != null) {
            canvas.image(face, 0, 0, face.width(), face.height(),
                    SIZE - face.width() / 2f, 25, face.width() / 2f, face.height() / 2f);
        }
        canvas.textFont(TEXT);
        canvas.textAlign(Canvas.LEFT, Canvas.BASELINE);
        canvas.fill(0);
        canvas.text(TITLE, 10, 20);
        canvas.text(NAME, SIZE - NAME.length() * 9, 20);
        canvas.text(HELP, 10, SIZE - 10);
        canvas.noFill();
        canvas.stroke(GREEN);
        canvas.strokeWeight(2);
        if (distinct()) { // two constraints on one t have no polynomial through them
            canvas.beginShape();
            for (int i = 0; i < SIZE; i++) {
                canvas.vertex(i, (float) Neville.iterative(ts, ys, i));
            }
            canvas.endShape();
        }
        canvas.fill(255);
        for (int i = 0; i < ts.length; i++) {
            canvas.ellipse((float) ts[i], (float) ys[i], DISK, DISK);
        }
        canvas.fill(0);
        for (int i = 0; i < ts.length; i++) {
            canvas.text(String.valueOf(i), (float) ts[i] - 4, (float) ys[i] + 4);
        }
    }
}
