package lagrange.mode;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;

/** A file's points: off the stage refused by name, on it moved into the area with a word, never in silence. */
class PlacementTest {

    private static final Area AREA = new Area(10, 122, 590, 520);

    @Test
    void aPointOffTheStageIsRefusedWithItsExactCoordinates() {
        Placement placement = new Placement(AREA, "points");
        assertEquals("points[3] at (10, 1.0E308) is off the window (0..599 x 0..599)", placement.refusal(3, 10, 1e308));
        assertEquals("points[0] at (-0.5, 300) is off the window (0..599 x 0..599)", placement.refusal(0, -0.5, 300));
        assertEquals("points[0] at (599.5, 300) is off the window (0..599 x 0..599)", placement.refusal(0, 599.5, 300));
        assertEquals("points[0] at (300, -1) is off the window (0..599 x 0..599)", placement.refusal(0, 300, -1));
        assertEquals("points[0] at (300, 600) is off the window (0..599 x 0..599)", placement.refusal(0, 300, 600));
        for (double[] corner : new double[][] {{0, 0}, {599, 599}, {20, 100}, {300, 300}}) {
            assertEquals("", placement.refusal(0, corner[0], corner[1]), "on the stage");
        }
    }

    @Test
    void aPointOnTheStageOutsideTheAreaIsMovedInAndSaid() {
        Placement placement = new Placement(AREA, "points");
        assertArrayEquals(new double[] {300, 300}, placement.place(0, 300, 300));
        assertEquals("", placement.note(), "nothing moved, nothing to say");
        assertArrayEquals(new double[] {20, 122}, placement.place(1, 20, 100));
        assertEquals("points[1] moved from (20, 100) to (20, 122), into the drawing area 10..590 x 122..520",
                placement.note());
        assertArrayEquals(new double[] {10, 300}, placement.place(2, 5, 300));
        assertArrayEquals(new double[] {590, 520}, placement.place(3, 599.5, 599));
        assertEquals("points[1] moved from (20, 100) to (20, 122) (and 2 other points), into the drawing area "
                + "10..590 x 122..520", placement.note());
    }

    @Test
    void oneMoreMovedPointIsCountedInTheSingular() {
        Placement placement = new Placement(AREA, "keyframes");
        placement.place(0, 300, 0);
        placement.place(1, 300, 599);
        assertEquals("keyframes[0] moved from (300, 0) to (300, 122) (and 1 other point), into the drawing area "
                + "10..590 x 122..520", placement.note());
    }

    @Test
    void numbersAreWrittenExactlyNeverThroughALong() {
        assertEquals("100", Words.number(100));
        assertEquals("-3", Words.number(-3));
        assertEquals("0.33", Words.number(0.33));
        assertEquals("1.0E308", Words.number(1e308));
        assertEquals("-1.0E308", Words.number(-1e308));
        assertEquals("999999999999999", Words.number(999_999_999_999_999.0));
        assertEquals("1.0E15", Words.number(1e15));
        assertEquals("-1.0E15", Words.number(-1e15));
        assertEquals("(20, 100.5)", Words.point(20, 100.5));
        assertEquals("0.5..599 x 0..1.0E15", new Area(0.5, 0, 599, 1e15).describe());
    }
}
