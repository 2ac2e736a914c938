package lagrange.window;

/**
 * Where the stage and the column lie in a window (window pixels, y down; Processing's width and
 * height, before the screen's density). The stage is the fixed {@link #STAGE} x {@link #STAGE}
 * square that every model, file and test uses, scaled uniformly and never stretched. The column
 * holds the panels that explain the drawing (the pyramid, the legend, the lesson's caption, long
 * messages), so that none of them lies over what it explains: beside the stage when the window is
 * wide ({@link #WIDE}), else in a band below it that the stage makes room for. Both are drawn at
 * their own scale: a column unit is {@code columnScale} window pixels.
 *
 * @param width the window's width
 * @param height the window's height
 * @param wide whether the column stands beside the stage
 * @param stageX the stage's left edge
 * @param stageY the stage's top edge
 * @param scale window pixels per stage unit
 * @param columnX the column's left edge
 * @param columnY the column's top edge
 * @param columnScale window pixels per column unit
 * @param columnWidth the column's width, in its units
 * @param columnHeight the column's height, in its units (0 when a square window has no band)
 */
public record Layout(int width, int height, boolean wide, double stageX, double stageY, double scale, double columnX, double columnY,
        double columnScale, double columnWidth, double columnHeight) {

    /** The stage's side, in its own units. */
    public static final int STAGE = 600;
    /** A window at least this many times wider than tall puts the column beside the stage. */
    public static final double WIDE = 1.3;
    /** The stage takes at most this share of a wide window's width, so that the column has room. */
    static final double STAGE_SHARE = 0.6;
    /** A column beside the stage is at most this many units wide; wider windows centre the two. */
    static final double WIDEST_COLUMN = 600;
    /**
     * A band shrinks the stage to no less than this share of its side: the stage's body text,
     * 14 units, stays at 11 pixels or more in the default 600 x 600 window (issue 27, item 2).
     */
    public static final double SMALLEST_STAGE = 11.0 / 14;

    /**
     * The layout of a window {@code width} x {@code height}. In a square window (narrower than
     * {@link #WIDE} times its height) the band below the stage is {@code band} column units
     * high (at most what leaves the stage {@link #SMALLEST_STAGE} of its side), and none when {@code band} is 0; the band
     * and the stage are then scaled as the stage alone would be, so that text in the band is as
     * large as in a window with no band.
     *
     * @throws IllegalArgumentException if a side is below 1 or the band is negative or not finite
     */
    public static Layout of(int width, int height, double band) {
        if (width < 1 || height < 1) {
            throw new IllegalArgumentException("a window of " + width + " x " + height + " pixels has no room");
        }
        if (!(band >= 0) || Double.isInfinite(band)) {
            throw new IllegalArgumentException("a band is 0 or more units high, not " + band);
        }
        return isWide(width, height) ? wide(width, height) : square(width, height, band);
    }

    /** Whether a window of this size puts the column beside the stage. */
    public static boolean isWide(int width, int height) {
        return width >= WIDE * height;
    }

    private static Layout wide(int width, int height) {
        double side = Math.min(height, STAGE_SHARE * width);
        double scale = side / STAGE;
        double column = Math.min((width - side) / scale, WIDEST_COLUMN);
        double left = (width - side - column * scale) / 2;
        double top = (height - side) / 2;
        return new Layout(width, height, true, left, top, scale, left + side, top, scale, column, STAGE);
    }

    private static Layout square(int width, int height, double band) {
        double scale = Math.min(width, height) / (double) STAGE;
        double bandPixels = Math.max(0, Math.min(band * scale, height - SMALLEST_STAGE * Math.min(width, height)));
        double side = Math.min(width, height - bandPixels);
        double top = (height - side - bandPixels) / 2;
        return new Layout(width, height, false, (width - side) / 2, top, side / STAGE, (width - STAGE * scale) / 2, top + side,
                scale, STAGE, bandPixels / scale);
    }

    /** The stage's x of window x. */
    public double stageX(double windowX) {
        return (windowX - stageX) / scale;
    }

    /** The stage's y of window y. */
    public double stageY(double windowY) {
        return (windowY - stageY) / scale;
    }

    /** Whether window point (x, y) lies on the stage. */
    public boolean onStage(double windowX, double windowY) {
        double x = stageX(windowX);
        double y = stageY(windowY);
        return x >= 0 && x < STAGE && y >= 0 && y < STAGE;
    }

    /** Whether the layout has a column to draw in (a square window may have none). */
    public boolean hasColumn() {
        return columnHeight > 0;
    }
}
