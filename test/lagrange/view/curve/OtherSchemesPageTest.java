package lagrange.view.curve;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.File;
import java.util.List;
import lagrange.curve.SubdivisionCurve;
import lagrange.view.Opener;
import lagrange.view.OpenerTest;
import org.junit.jupiter.api.Test;

/**
 * The lesson's page on the other schemes names its curves as the legend beside them does (issue
 * 27, item 7): a caption that says "the four-point curve" over a legend that says "Neville
 * subdivision, chordal t" leaves a class looking for a curve that is not drawn.
 */
class OtherSchemesPageTest {

    private static final File PAGE = new File("data/lesson/13-other-schemes.json");

    @Test
    void theCaptionNamesEveryCurveByItsLegendLabel() throws Exception {
        OpenerTest fresh = new OpenerTest();
        Opener.Opened opened = new Opener(new File("target/none"), new File("target/none"), fresh.views).open(PAGE);
        assertEquals(1, opened.view(), opened.message());
        SubdivisionCurve curve = (SubdivisionCurve) fresh.views.get(1).mode();
        List<String> labels = CurveLegend.labels(curve.settings());
        assertEquals(3, labels.size(), "the lecture's curve, Catmull-Rom and a J-spline: " + labels);
        String caption = lagrange.lesson.LessonText.notes(PAGE).caption();
        for (String label : labels) {
            assertTrue(caption.contains(label), "the caption names \"" + label + "\": " + caption);
        }
    }
}
