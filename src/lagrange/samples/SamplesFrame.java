package lagrange.samples;

import lagrange.mode.Area;

/**
 * Where the mode draws, in stage pixels (y down): the function's panel above, its x from a to b
 * and its y over the function's range, and under it the error panel, |P - f| on a log scale
 * from {@link #SMALLEST_ERROR} to {@link #LARGEST_ERROR}. Room is left on the left for the
 * axes' labels and between the panels for the x axis's. Values beyond a panel map beyond its
 * edge, where the drawing clips them; {@link #clampY} keeps a dragged sample inside.
 */
public final class SamplesFrame {

    /** Below round-off of values near 1: an exact zero error is drawn here, at the bottom. */
    public static final double SMALLEST_ERROR = 1e-16;
    /** Above the swings of 40 equispaced nodes' polynomial of Runge's function near the ends, clipped. */
    public static final double LARGEST_ERROR = 1e4;
    /** Pixels on the left for the labels of the y axes. */
    static final int LABEL_ROOM = 46;
    /** Pixels between the panels, for the x axis's labels. */
    static final int AXIS_ROOM = 22;
    /** The share of the height the error panel takes. */
    private static final double ERROR_SHARE = 0.3;

    private final int left;
    private final int right;
    private final int top;
    private final int bottom;
    private final int errorTop;
    private final int errorBottom;

    /** The frame in {@code area}, the free part of the stage. */
    public SamplesFrame(Area area) {
        left = (int) Math.ceil(area.left()) + LABEL_ROOM;
        right = (int) Math.floor(area.right()) - 4;
        top = (int) Math.ceil(area.top());
        errorBottom = (int) Math.floor(area.bottom());
        int errorHeight = (int) Math.round(ERROR_SHARE * (errorBottom - top));
        errorTop = errorBottom - errorHeight;
        bottom = errorTop - AXIS_ROOM;
        if (right - left < 2 || bottom - top < 2 || errorHeight < 2) {
            throw new IllegalArgumentException("the area " + area + " is too small for the samples' plot");
        }
    }

    public int left() {
        return left;
    }

    public int right() {
        return right;
    }

    /** The function panel's top and bottom. */
    public int top() {
        return top;
    }

    public int bottom() {
        return bottom;
    }

    public int errorTop() {
        return errorTop;
    }

    public int errorBottom() {
        return errorBottom;
    }

    /** The plotted columns, left..right: one sample each. */
    public int columns() {
        return right - left + 1;
    }

    /** The x of column c (0 = left) on [a, b]: exactly a and b at the ends. */
    public double x(int column) {
        double width = SampledFunction.B - SampledFunction.A;
        int last = columns() - 1;
        return column <= last - column ? SampledFunction.A + column * width / last
                : SampledFunction.B - (last - column) * width / last;
    }

    /** The stage x of a value x of [a, b]. */
    public double pixelX(double x) {
        return left + (x - SampledFunction.A) / (SampledFunction.B - SampledFunction.A) * (right - left);
    }

    /** The stage y of f's value y, over the function's range (beyond it when y is). */
    public double pixelY(SampledFunction f, double y) {
        return bottom - (y - f.low()) / (f.high() - f.low()) * (bottom - top);
    }

    /** f's value at stage y: the inverse of {@link #pixelY}. */
    public double valueAt(SampledFunction f, double pixelY) {
        return f.low() + (bottom - pixelY) / (bottom - top) * (f.high() - f.low());
    }

    /** A stage y kept inside the function panel. */
    public double clampY(double pixelY) {
        return Math.max(top, Math.min(pixelY, bottom));
    }

    /**
     * The stage y of an error on the log scale: an error below {@link #SMALLEST_ERROR} (0 at a
     * node) at the panel's bottom, one above {@link #LARGEST_ERROR} above its top, where the
     * drawing clips it; never beyond a panel's height past the top, never NaN.
     */
    public double errorY(double error) {
        double decades = Math.log10(Math.max(error, SMALLEST_ERROR));
        double low = Math.log10(SMALLEST_ERROR);
        double share = (decades - low) / (Math.log10(LARGEST_ERROR) - low);
        double y = errorBottom - share * (errorBottom - errorTop);
        // an infinite error (which a finite polynomial does not have) stays a number too
        return Math.max(2 * errorTop - errorBottom, Math.min(y, errorBottom));
    }
}
