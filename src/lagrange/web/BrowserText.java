package lagrange.web;

import java.util.HashMap;
import java.util.Map;
import lagrange.draw.Canvas;
import lagrange.draw.Face;
import org.teavm.jso.canvas.TextMetrics;

/**
 * Text on the HTML canvas placed by Processing's rules, so that a view lays out the same on
 * every surface: horizontally the context's own left, center or right; vertically from the
 * baseline by the face's ascent and descent as {@link #ascent} and {@link #descent} give them
 * (CENTER puts the baseline at y + ascent / 2, TOP at y + ascent, BOTTOM at y - descent). Widths
 * are the browser's fractional {@code measureText}, kept per face, since a view measures the
 * same words every frame to fit them.
 */
final class BrowserText {

    /** More texts than a frame measures: then the face's widths start over. */
    private static final int MOST_KEPT = 2048;

    private final ContextState state;
    private Face face = new Face(Face.SANS, false, 12);
    private String css = face.css();
    private int horizontal = Canvas.LEFT;
    private int vertical = Canvas.BASELINE;
    /** Per face (its CSS): its ascent and descent, measured once. */
    private final Map<String, float[]> extents = new HashMap<>();
    private final Map<String, Map<String, Float>> widths = new HashMap<>();

    BrowserText(ContextState state) {
        this.state = state;
    }

    void face(Face face) {
        this.face = face;
        this.css = face.css();
    }

    Face face() {
        return face;
    }

    void align(int horizontal, int vertical) {
        this.horizontal = horizontal;
        this.vertical = vertical;
    }

    /** Draws one line in {@code colour} (CSS), with the context already in the canvas's units. */
    void draw(String line, float x, float y, String colour) {
        state.font(css);
        state.fillStyle(colour);
        state.textAlign(horizontal == Canvas.CENTER ? "center" : horizontal == Canvas.RIGHT ? "right" : "left");
        state.context().fillText(line, x, baseline(y));
    }

    /** Where the baseline of a line placed at y lies, by the vertical alignment. */
    float baseline(float y) {
        if (vertical == Canvas.TOP) {
            return y + ascent();
        }
        if (vertical == Canvas.CENTER) {
            return y + ascent() / 2;
        }
        if (vertical == Canvas.BOTTOM) {
            return y - descent();
        }
        return y;
    }

    float width(String line) {
        Map<String, Float> measured = widths.computeIfAbsent(css, key -> new HashMap<>());
        Float width = measured.get(line);
        if (width == null) {
            if (measured.size() >= MOST_KEPT) {
                measured.clear();
            }
            state.font(css);
            width = (float) state.context().measureText(line).getWidth();
            measured.put(line, width);
        }
        return width;
    }

    float ascent() {
        return extents()[0];
    }

    float descent() {
        return extents()[1];
    }

    /** The face's own ascent and descent (its font box, the same for every text), measured once. */
    private float[] extents() {
        float[] extent = extents.get(css);
        if (extent == null) {
            state.font(css);
            TextMetrics metrics = state.context().measureText("d");
            extent = new float[] {(float) metrics.getFontBoundingBoxAscent(), (float) metrics.getFontBoundingBoxDescent()};
            extents.put(css, extent);
        }
        return extent;
    }

    /** Forgets what was measured: the faces loaded since, and measure otherwise. */
    void remeasure() {
        extents.clear();
        widths.clear();
    }
}
