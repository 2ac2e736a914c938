package lagrange.web;

import org.teavm.jso.canvas.CanvasRenderingContext2D;

/**
 * What is set on an HTML canvas's context now, so that each property is written only when it
 * changes: the context parses a colour or a font on every write, and a frame draws hundreds of
 * shapes in a few styles. After the context's own {@code restore()} (which ends a clip) nothing
 * is known, and everything is written again on its next use.
 */
final class ContextState {

    private final CanvasRenderingContext2D context;
    private String fillStyle;
    private String strokeStyle;
    private double lineWidth = Double.NaN;
    private String lineCap;
    private String lineJoin;
    private String font;
    private String textAlign;
    private double[] transform;

    ContextState(CanvasRenderingContext2D context) {
        this.context = context;
        forget();
    }

    CanvasRenderingContext2D context() {
        return context;
    }

    /** After {@code restore()}: the context's properties are whatever they were at its {@code save()}. */
    void forget() {
        fillStyle = null;
        strokeStyle = null;
        lineWidth = Double.NaN;
        lineCap = null;
        lineJoin = null;
        font = null;
        textAlign = null;
        transform = null;
        context.setTextBaseline("alphabetic");
    }

    void fillStyle(String css) {
        if (!css.equals(fillStyle)) {
            context.setFillStyle(css);
            fillStyle = css;
        }
    }

    void strokeStyle(String css) {
        if (!css.equals(strokeStyle)) {
            context.setStrokeStyle(css);
            strokeStyle = css;
        }
    }

    void lineWidth(double width) {
        if (width != lineWidth) {
            context.setLineWidth(width);
            lineWidth = width;
        }
    }

    void lineCap(String cap) {
        if (!cap.equals(lineCap)) {
            context.setLineCap(cap);
            lineCap = cap;
        }
    }

    void lineJoin(String join) {
        if (!join.equals(lineJoin)) {
            context.setLineJoin(join);
            lineJoin = join;
        }
    }

    void font(String css) {
        if (!css.equals(font)) {
            context.setFont(css);
            font = css;
        }
    }

    void textAlign(String align) {
        if (!align.equals(textAlign)) {
            context.setTextAlign(align);
            textAlign = align;
        }
    }

    /** The transform from the canvas's units to its device pixels: x' = scale x + dx, likewise y. */
    void transform(double scale, double dx, double dy) {
        if (transform == null || transform[0] != scale || transform[1] != dx || transform[2] != dy) {
            context.setTransform(scale, 0, 0, scale, dx, dy);
            transform = new double[] {scale, dx, dy};
        }
    }
}
