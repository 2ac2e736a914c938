package lagrange.view.samples;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.File;
import java.util.List;
import lagrange.view.DrawnScene;
import lagrange.view.Frame;
import lagrange.view.Opener;
import lagrange.view.OpenerTest;
import org.junit.jupiter.api.Test;

/**
 * The samples mode's labels stay clear of its curves (issue 27, item 16): at n = 40 the error
 * curve ran through its "|P(x) - f(x)|, log scale" label. At every n from 2 to 40, equispaced
 * and Chebyshev, no pixel inside a legend line's box has the curves' colours, only the text's
 * greys, its own colour and white.
 */
class SamplesLabelsClearTest {

    /** A pixel a curve coloured: far from grey (the axis text, f's grey legend, white). */
    private static boolean coloured(int argb) {
        int r = argb >> 16 & 0xFF;
        int g = argb >> 8 & 0xFF;
        int b = argb & 0xFF;
        return Math.max(r, Math.max(g, b)) - Math.min(r, Math.min(g, b)) > 60;
    }

    @Test
    void noCurveRunsThroughTheErrorPanelsLabelOrFsLegendAtAnyN() {
        OpenerTest fresh = new OpenerTest();
        int view = new Opener(new File("target/none"), new File("target/none"), fresh.views)
                .open(new File("data/examples/8-runge-11-equispaced.json")).view();
        assertEquals(3, view, "the samples mode");
        int checked = 0;
        for (char spacing : new char[] {'e', 'c'}) {
            while (fresh.samples.n() > 2) {
                fresh.samples.key(',', 300, 300);
            }
            for (int n = 2; n <= 40; n++) {
                DrawnScene drawn = DrawnScene.of(new Frame.Content(fresh.views.get(view), view, 4, "", List.of(), ""), 600, 600);
                for (String label : List.of("|P(x) - f(x)|, log scale", "f(x) = ")) {
                    DrawnScene.Text text = drawn.textsWith(label).get(0);
                    int crossed = 0;
                    for (int y = (int) Math.ceil(text.top()); y < (int) text.bottom(); y++) {
                        for (int x = (int) Math.ceil(text.left()); x < (int) text.right(); x++) {
                            crossed += coloured(drawn.pixel(x, y)) ? 1 : 0;
                        }
                    }
                    assertEquals(0, crossed, "n = " + fresh.samples.n() + " (" + spacing + "): coloured pixels in \""
                            + text.text() + "\"");
                    checked++;
                }
                fresh.samples.key('.', 300, 300);
            }
            fresh.samples.key('c', 300, 300);
        }
        assertTrue(checked == 2 * 2 * 39, checked + " frames");
    }
}
