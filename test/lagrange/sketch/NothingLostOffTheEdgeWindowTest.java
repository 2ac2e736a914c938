package lagrange.sketch;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.File;
import java.util.ArrayList;
import java.util.List;
import lagrange.lesson.Lesson;
import lagrange.view.DrawnScene;
import lagrange.view.TextRules;
import org.junit.jupiter.api.Test;
import processing.data.JSONObject;

/**
 * Nothing is lost off the bottom of the default 600 x 600 window (issue 27, item 2), in the real
 * window: the lesson walked with PAGE DOWN, each page snapped before and after ENTER, then the
 * plot of the lecture's five points (the first example, 'o') with its pyramid ('v') and each
 * explanation ('e'). In each snapshot every text shown is
 * whole inside the window and its clip and at least 11 px high (the rules of
 * NothingLostOffTheEdgeTest, {@link TextRules}), and what the frame holds but does not show (a
 * panel's lines clipped away, the page's caption, the pyramid the JSON has) is there only where
 * the column's last line says that more follows. The JPEG shows each of those texts where the SVG
 * puts them, and the note in its colour.
 */
class NothingLostOffTheEdgeWindowTest {

    private static final int SIDE = 600;
    /** Column.MORE_COLOUR: the note that more follows, in the window's pixels. */
    private static final int NOTE_COLOUR = 0x8A3A00;
    /** The pyramid's panel begins so (PyramidPanel): the plot's JSON has a "tableau" while it is on. */
    private static final String PYRAMID_TITLE = "Neville's pyramid at t*";
    private static final int EXPLANATIONS = 5;

    private final List<String> problems = new ArrayList<>();
    private int notes;

    @Test
    void everyLessonPageThePyramidAndEachExplanationShowWholeOrSayThatMoreFollows() throws Exception {
        int pages = Lesson.pagesIn(new File("data", "lesson")).size();
        try (RealWindow window = new RealWindow("--lesson")) {
            for (int page = 1; page <= pages; page++) {
                check(WindowSnap.take(window), page);
                window.keyInPlace("Return");
                check(WindowSnap.take(window), page);
                window.keyInPlace("Next");
            }
            window.keyInPlace("l"); // out of the lesson, in the mode of its last page
            window.keyInPlace("o"); // the first example: the plot of the lecture's five points, the pyramid off
            window.keyInPlace("v");
            for (int explanation = 0; explanation < EXPLANATIONS; explanation++) {
                WindowSnap snap = WindowSnap.take(window);
                assertEquals("function plot", snap.data().getString("mode"), snap.scene());
                assertTrue(snap.data().hasKey("tableau"), snap.scene() + ": 'v' shows the pyramid");
                check(snap, 0);
                window.keyInPlace("e");
            }
        }
        assertTrue(problems.isEmpty(), problems.size() + " problems:\n" + String.join("\n", problems));
        assertTrue(notes > 0, "some frame has more than its column holds, and says so");
    }

    /** What is wrong with one snapshot, added to {@link #problems}; {@code page} 0 outside the lesson. */
    private void check(WindowSnap snap, int page) {
        String scene = snap.scene();
        assertEquals(SIDE, snap.picture().getWidth(), scene);
        assertEquals(SIDE, snap.picture().getHeight(), scene);
        JSONObject lesson = snap.data().getJSONObject("lesson");
        assertEquals(page, lesson == null ? 0 : lesson.getInt("page"), scene + ": the keys reached the window");
        List<DrawnScene.Text> texts = snap.svg().texts;
        problems.addAll(TextRules.wholeAndLargeEnough(scene, texts, SIDE, SIDE));
        problems.addAll(TextRules.hiddenOnlyWhereMoreFollows(scene, texts));
        problems.addAll(snap.unseenTexts());
        if (TextRules.saysMoreFollows(texts)) {
            notes++;
            for (DrawnScene.Text note : texts) {
                if (note.text().startsWith(TextRules.MORE_FOLLOWS) && !snap.shows(note, NOTE_COLOUR)) {
                    problems.add(scene + ": the window does not show \"" + note.text() + "\" where the SVG has it");
                }
            }
            return;
        }
        String shown = withoutSpaces(snap.svg().shownText());
        if (lesson != null && !shown.contains(withoutSpaces(lesson.getString("caption")))) {
            problems.add(scene + ": the caption is not shown whole, and nothing says more follows: "
                    + lesson.getString("caption"));
        }
        if (snap.data().hasKey("tableau") && !shown.contains(withoutSpaces(PYRAMID_TITLE))) {
            problems.add(scene + ": the pyramid is on but not shown, and nothing says more follows");
        }
    }

    /** A caption wraps at spaces: compared without them, its lines read as the caption. */
    private static String withoutSpaces(String text) {
        return text.replaceAll("\\s+", "");
    }
}
