package lagrange.mode;

/**
 * The rectangle of the window where a mode keeps the points a user places (window pixels, y
 * down): edits that would take a point outside put it on the nearest edge instead, so no point is
 * ever lost off the window or under its text.
 */
public record Area(double left, double top, double right, double bottom) {

    /** @throws IllegalArgumentException if a side is not finite or the rectangle is empty */
    public Area {
        for (double side : new double[] {left, top, right, bottom}) {
            if (!Double.isFinite(side)) {
                throw new IllegalArgumentException("the sides of an area must be finite: " + side);
            }
        }
        if (left > right || top > bottom) {
            throw new IllegalArgumentException("the area " + left + ".." + right + " x " + top + ".." + bottom
                    + " is empty");
        }
    }

    /**
     * The stage: the {@link lagrange.window.Layout#STAGE} square (window pixels at the default
     * size) that every mode draws in and every file's coordinates are in. A point of a file off
     * it was never on a window.
     */
    public static final Area STAGE = window(lagrange.window.Layout.STAGE, lagrange.window.Layout.STAGE);

    /** All the pixels of a window of the given size. */
    public static Area window(double width, double height) {
        return new Area(0, 0, width - 1, height - 1);
    }

    /** Whether (x, y) lies inside the area grown by {@code slack} on every side. */
    public boolean contains(double x, double y, double slack) {
        return x >= left - slack && x <= right + slack && y >= top - slack && y <= bottom + slack;
    }

    /** The area's sides as a refusal writes them: "0..599 x 0..599". */
    public String describe() {
        return Words.number(left) + ".." + Words.number(right) + " x " + Words.number(top) + ".." + Words.number(bottom);
    }

    public double clampX(double x) {
        return Math.max(left, Math.min(x, right));
    }

    public double clampY(double y) {
        return Math.max(top, Math.min(y, bottom));
    }
}
