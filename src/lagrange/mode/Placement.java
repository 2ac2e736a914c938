package lagrange.mode;

/**
 * Where a file's points go when a mode opens them: a point off the stage was never on a window,
 * and is refused by name; a point on the stage but outside the mode's area (under the header,
 * say) is moved to the area's nearest point, as a click there would be, and the move is said,
 * never made in silence. One placement serves one file's array of points.
 */
public final class Placement {

    private final Area area;
    /** The array's name in the file, such as "points". */
    private final String field;
    private int moved;
    private String first = "";

    /** Points of the file's array {@code field}, kept inside {@code area}. */
    public Placement(Area area, String field) {
        this.area = area;
        this.field = field;
    }

    /** Why point i at (x, y) cannot be opened: "" when it lies on the stage. */
    public String refusal(int i, double x, double y) {
        if (Area.STAGE.contains(x, y, 0)) {
            return "";
        }
        return field + "[" + i + "] at " + Words.point(x, y) + " is off the window ("
                + Area.STAGE.describe() + ")";
    }

    /** Point i in the area, as {x, y}: where it is, or the area's nearest point, a move it records. */
    public double[] place(int i, double x, double y) {
        double inX = area.clampX(x);
        double inY = area.clampY(y);
        if ((inX != x || inY != y) && moved++ == 0) {
            first = field + "[" + i + "] moved from " + Words.point(x, y) + " to " + Words.point(inX, inY);
        }
        return new double[] {inX, inY};
    }

    /** What was moved, to be said when the file opens: "" when nothing was. */
    public String note() {
        if (moved == 0) {
            return "";
        }
        String more = moved == 1 ? "" : " (and " + Words.count(moved - 1, "other point") + ")";
        return first + more + ", into the drawing area " + area.describe();
    }
}
