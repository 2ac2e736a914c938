package lagrange.sketch;

import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import lagrange.window.Layout;
import org.junit.jupiter.api.Test;

/**
 * A wide window outside the lesson never leaves the column empty (issue 27, item 4): in a real
 * 1280 x 720 window, each mode's snapshot (its SVG, the same frame as shapes and texts) shows the
 * mode's panel with the model's figures; 'h' hides it, and the column then says how to show it.
 */
class ModePanelsWindowTest {

    /** A text of each mode's panel, in mode order; the curve mode's legend is another's to test. */
    private static final String PLOT = "P(t*) = \u03a3 wi(t*) Pi = ";
    private static final String KEYFRAMES = "2 keyframes: global polynomial";
    private static final String SAMPLES = "max |P(x) - f(x)| = 1.92 at x = ";
    private static final String HINT = "h: show the mode";

    @Test
    void eachModeShowsItsPanelBesideTheStageAndHHidesIt() throws Exception {
        try (RealWindow window = new RealWindow("--size=1280x720")) {
            window.key("p");
            String plot = svg(window, "P000.svg");
            assertTrue(plot.contains(PLOT), "the plot's weights at t*");
            assertTrue(plot.contains("wi(t*)"), "the weights' column");

            window.keyInPlace("Tab");
            window.keyInPlace("Tab"); // the animation: two keyframes
            Layout layout = Layout.of(1280, 720, 0);
            for (int[] at : new int[][] {{200, 250}, {400, 300}}) {
                window.click((int) Math.round(layout.stageX() + at[0] * layout.scale()),
                        (int) Math.round(layout.stageY() + at[1] * layout.scale()));
            }
            window.keyInPlace("p");
            String animation = svg(window, "P001.svg");
            assertTrue(animation.contains(KEYFRAMES), "the keyframes' table's title");
            assertTrue(animation.contains("(200, 250)") && animation.contains("(400, 300)"), "each keyframe's row");

            window.keyInPlace("Tab");
            window.keyInPlace("p");
            String samples = svg(window, "P002.svg");
            assertTrue(samples.contains(SAMPLES), "the samples' figures");
            assertTrue(samples.contains("Lebesgue constant 29.9"));
            assertFalse(samples.contains(HINT), "shown: no hint");

            window.keyInPlace("h");
            window.keyInPlace("p");
            String hidden = svg(window, "P003.svg");
            assertFalse(hidden.contains("Lebesgue constant"), "h hides the figures");
            assertTrue(hidden.contains(HINT), "and the column says how to show them again");

            window.keyInPlace("h");
            window.keyInPlace("p");
            assertTrue(svg(window, "P004.svg").contains("Lebesgue constant 29.9"), "h again shows them");
        }
    }

    private static String svg(RealWindow window, String name) throws Exception {
        return Files.readString(window.awaitPicture(name), StandardCharsets.UTF_8);
    }
}
