package lagrange.view;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import lagrange.mode.Mode;
import lagrange.plot.FunctionPlot;
import lagrange.plot.Pyramid;
import lagrange.view.plot.FunctionPlotView;
import lagrange.window.Layout;
import org.junit.jupiter.api.Test;

/**
 * 'v' shows the pyramid in the default 600 x 600 window too: where the band below the stage has
 * no room for its three rows around the chosen level it shows fewer, at least the chosen level
 * (the entries whose curves the stage draws in their shades) with the weights, and says that
 * more follows; it showed only "More below" for the sketch's own five points. Beside the stage
 * it stands whole.
 */
class PyramidInTheBandTest {

    /** The plot with {@code points} constraints, the pyramid on, the probe at t* = 300 and {@code ups} levels up. */
    private static FunctionPlot plot(int points, int ups) {
        FunctionPlot plot = new FunctionPlot(Layout.STAGE, Layout.STAGE);
        while (plot.n() > points) {
            plot.key(',', 0, 0);
        }
        for (int t = 50; plot.n() < points; t += 500 / points) {
            plot.key('.', t, 250 + (plot.count() % 3) * 40);
        }
        plot.key('v', 0, 0);
        plot.hover(300, 300);
        for (int up = 0; up < ups; up++) {
            plot.arrow(Mode.Arrow.UP);
        }
        return plot;
    }

    private static List<DrawnScene.Text> drawn(FunctionPlot plot, int width, int height) {
        View view = new FunctionPlotView(plot, Offscreen.FONTS);
        return DrawnScene.of(new Frame.Content(view, 0, 4, "", List.of()), width, height).texts;
    }

    /** Whether every entry of row {@code j} is drawn, whole inside a window {@code height} high. */
    private static boolean rowShown(List<DrawnScene.Text> texts, int n, int j, int height) {
        for (int i = 0; i + j < n; i++) {
            String name = Pyramid.name(j, i) + " ";
            boolean found = texts.stream().anyMatch(t -> (t.text() + " ").startsWith(name) && t.bottom() <= height);
            if (!found) {
                return false;
            }
        }
        return true;
    }

    @Test
    void theChosenLevelShowsInTheDefaultWindow() {
        for (int points : new int[] {4, 5, 7, FunctionPlot.MAX_CONSTRAINTS}) {
            for (int ups : new int[] {0, 2}) {
                FunctionPlot plot = plot(points, ups);
                int level = plot.pyramid().level();
                List<DrawnScene.Text> texts = drawn(plot, 600, 600);
                String said = points + " points, level " + level + ": " + texts.stream().map(DrawnScene.Text::text).toList();
                assertTrue(texts.stream().anyMatch(t -> t.text().startsWith("Neville's pyramid at t* = 300")), said);
                assertTrue(rowShown(texts, points, level, 600), "the chosen level, " + said);
                assertTrue(texts.stream().anyMatch(t -> t.text().equals("w" + (points - 1)) && t.bottom() <= 600),
                        "the weights, " + said);
                // four points' three rows fit on a line an entry; from five on, an entry takes two or three
                boolean fewerRows = points > 4;
                assertEquals(fewerRows, texts.stream().anyMatch(t -> t.text().startsWith("More below")), "more follows, " + said);
            }
        }
    }

    @Test
    void besideTheStageEveryRowShows() {
        FunctionPlot plot = plot(FunctionPlot.MAX_CONSTRAINTS, 0);
        List<DrawnScene.Text> texts = drawn(plot, 1920, 1080);
        for (int j = 0; j < FunctionPlot.MAX_CONSTRAINTS; j++) {
            assertTrue(rowShown(texts, FunctionPlot.MAX_CONSTRAINTS, j, 1080), "row " + j);
        }
        assertFalse(texts.stream().anyMatch(t -> t.text().startsWith("More below")), "nothing more below");
    }
}
