package lagrange.animation;

/**
 * Where the timeline lies in the window (pixels, y down): a horizontal line from {@code left} to
 * {@code right} at height {@code y}, spanning the first keyframe's time to the last's. The view
 * draws it here and a press within {@link #REACH} of it scrubs the time, so both read one place.
 *
 * @param left where the first keyframe's time stands
 * @param right where the last keyframe's time stands
 * @param y the line's height
 */
public record Timeline(double left, double right, double y) {

    /**
     * Pixels between the window's sides and the line's ends: room for the end times' labels
     * ("12.5 s", 42 units, and the tick's 6) and a margin of 12 or more beyond them, which a
     * projector's edge or the column's divider leaves readable (issue 27, item 5).
     */
    public static final double SIDE_MARGIN = 60;
    /** The line's height above the window's bottom: above the help band and two message lines. */
    public static final double FROM_BOTTOM = 112;
    /** How far above and below the line a press still lands on it: the tick numbers' rows and the current time's. */
    public static final double REACH = 24;

    /** @throws IllegalArgumentException if a number is not finite or the line runs leftwards */
    public Timeline {
        if (!(Double.isFinite(left) && Double.isFinite(right) && Double.isFinite(y) && left < right)) {
            throw new IllegalArgumentException("a timeline from " + left + " to " + right + " at y = " + y
                    + " needs finite numbers and left < right");
        }
    }

    /** The timeline of a window of the given size: {@link #FROM_BOTTOM} above its bottom, {@link #SIDE_MARGIN} from its sides. */
    public static Timeline atBottom(double width, double height) {
        return new Timeline(SIDE_MARGIN, width - SIDE_MARGIN, height - FROM_BOTTOM);
    }

    /** Whether a press at (px, py) lands on the timeline: within {@link #REACH} of the line, between its ends. */
    public boolean contains(double px, double py) {
        return Math.abs(py - y) <= REACH && px >= left - REACH && px <= right + REACH;
    }

    /** Where time t stands: first at {@code left}, last at {@code right}; the middle when first == last. */
    public double x(double t, double first, double last) {
        double span = last - first;
        double fraction = span > 0 ? (t - first) / span : 1.0 / 2;
        return left + fraction * (right - left);
    }

    /** The time at px, clamped to [first, last]: the inverse of {@link #x}. */
    public double timeAt(double px, double first, double last) {
        double fraction = Math.max(0, Math.min(1, (px - left) / (right - left)));
        return first + fraction * (last - first);
    }
}
