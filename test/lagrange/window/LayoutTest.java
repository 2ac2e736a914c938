package lagrange.window;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.junit.jupiter.api.Test;

class LayoutTest {

    @Test
    void theDefaultWindowIsTheStageAtOnePixelPerUnitWithNoColumn() {
        Layout layout = Layout.of(600, 600, 0);
        assertFalse(layout.wide());
        assertEquals(0, layout.stageX());
        assertEquals(0, layout.stageY());
        assertEquals(1, layout.scale());
        assertFalse(layout.hasColumn());
        assertEquals(250, layout.stageX(250));
        assertEquals(599, layout.stageY(599));
    }

    @ParameterizedTest
    @CsvSource({
        // width, height, stage side (= the height: the stage fills it), column units
        "1280, 720, 720, 466.6666666666667",
        "1920, 1080, 1080, 466.6666666666667",
        // 0.6 of the width is less than the height: the stage gives the column 0.4 of the width
        "780, 600, 468, 400",
        // very wide: the column is at most 600 units, and the two are centred
        "4000, 1000, 1000, 600"})
    void aWideWindowPutsTheColumnBesideAStageScaledUniformly(int width, int height, double side, double column) {
        Layout layout = Layout.of(width, height, 500);
        assertTrue(layout.wide());
        assertEquals(side / 600, layout.scale(), 1e-15);
        assertEquals(layout.scale(), layout.columnScale());
        assertEquals(column, layout.columnWidth(), 1e-9);
        assertEquals(600, layout.columnHeight(), "as high as the stage");
        assertEquals(layout.stageX() + side, layout.columnX(), 1e-9, "right beside it");
        assertEquals((height - side) / 2, layout.stageY(), 1e-9);
        double used = side + column * layout.scale();
        assertEquals((width - used) / 2, layout.stageX(), 1e-9, "centred");
        assertTrue(layout.stageX() + used <= width + 1e-9);
    }

    @Test
    void theWindowIsWideFromOnePointThreeTimesItsHeight() {
        assertTrue(Layout.isWide(780, 600));
        assertFalse(Layout.isWide(779, 600));
        assertTrue(Layout.of(780, 600, 0).wide());
    }

    @Test
    void aSquareWindowsBandBelowTheStageTakesItsHeightAtTheWindowsScale() {
        Layout layout = Layout.of(600, 600, 120);
        assertFalse(layout.wide());
        assertEquals(120, layout.columnHeight(), 1e-12);
        assertEquals(1, layout.columnScale());
        assertEquals(480.0 / 600, layout.scale(), 1e-15);
        assertEquals(60, layout.stageX(), 1e-12, "the smaller stage centred");
        assertEquals(0, layout.stageY(), 1e-12);
        assertEquals(480, layout.columnY(), 1e-12, "right below it");
        assertEquals(0, layout.columnX(), 1e-12);
        assertTrue(layout.hasColumn());
    }

    @Test
    void aTallBandIsCutWhereTheStagesBodyTextWouldFallBelowElevenPixels() {
        Layout layout = Layout.of(600, 600, 1000);
        // 600 * 11/14 = 471.43 pixels of stage: 14-unit text at 11 pixels; the band gets the rest
        assertEquals(600 - 600 * 11.0 / 14, layout.columnHeight(), 1e-9);
        assertEquals(11.0 / 14, layout.scale(), 1e-15);
        assertEquals(11, 14 * layout.scale(), 1e-12);
        Layout tall = Layout.of(600, 900, 1000);
        assertEquals(900 - 600 * 11.0 / 14, tall.columnHeight(), 1e-9, "a taller window gives the band its height");
    }

    @Test
    void aTallWindowCentresTheStageAndItsBand() {
        Layout layout = Layout.of(600, 1000, 100);
        assertEquals(1, layout.scale(), "the band fits under the full-width stage");
        assertEquals(150, layout.stageY(), 1e-12, "(1000 - 600 - 100) / 2");
        assertEquals(750, layout.columnY(), 1e-12);
        Layout doubled = Layout.of(1200, 1000, 100);
        assertEquals(1000.0 / 600, doubled.columnScale(), 1e-15, "a band's scale is the stage's without it");
        assertEquals(100, doubled.columnX(), 1e-9, "centred: (1200 - 600 * 1000/600) / 2");
    }

    @Test
    void windowPointsMapToTheStageAndBack() {
        Layout layout = Layout.of(1280, 720, 0);
        double x = layout.stageX() + 300 * layout.scale();
        double y = layout.stageY() + 300 * layout.scale();
        assertEquals(300, layout.stageX(x), 1e-12);
        assertEquals(300, layout.stageY(y), 1e-12);
        assertTrue(layout.onStage(x, y));
        assertTrue(layout.onStage(layout.stageX(), layout.stageY()), "its top left corner");
        assertFalse(layout.onStage(layout.columnX() + 1, y), "the column is no stage");
        assertFalse(layout.onStage(layout.stageX() - 0.5, y));
        assertFalse(layout.onStage(x, layout.stageY() + 600 * layout.scale()), "the bottom edge is past it");
        assertFalse(layout.onStage(x, layout.stageY() - 0.5));
        assertFalse(layout.onStage(layout.stageX() + 600 * layout.scale(), y));
    }

    @Test
    void noRoomOrABadBandIsRefused() {
        assertThrows(IllegalArgumentException.class, () -> Layout.of(0, 600, 0));
        assertThrows(IllegalArgumentException.class, () -> Layout.of(600, 0, 0));
        assertThrows(IllegalArgumentException.class, () -> Layout.of(600, 600, -1));
        assertThrows(IllegalArgumentException.class, () -> Layout.of(600, 600, Double.NaN));
        assertThrows(IllegalArgumentException.class, () -> Layout.of(600, 600, Double.POSITIVE_INFINITY));
        assertEquals(1, Layout.of(1, 1, 0).width());
    }
}
