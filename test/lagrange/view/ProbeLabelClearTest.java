package lagrange.view;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

/**
 * A dot never sits on a label (issue 27, item 9): on the key idea's page B(t*)'s dot covered the
 * "0" of "t* = 200". On every lesson page and every example, at 600 x 600 and 1920 x 1080, no
 * disk drawn (a dot at t*, a point) lies on the probe's label.
 */
class ProbeLabelClearTest {

    private static void check(String scene, Frame.Content content, List<String> problems) {
        for (int[] size : new int[][] {{600, 600}, {1920, 1080}}) {
            DrawnScene drawn = DrawnScene.of(content, size[0], size[1]);
            problems.addAll(TextRules.probeLabelClear(scene + " at " + size[0] + " x " + size[1], drawn.texts, drawn.disks));
        }
    }

    @Test
    void noDiskLiesOnTheProbesLabelOnAnyLessonPageOrExample() {
        List<String> problems = new ArrayList<>();
        int pages = new ShownPages().eachLessonPage(page -> check(page.presenter.title(), page.content(), problems));
        int examples = ShownPages.eachExample((name, content) -> check(name, content, problems));
        assertTrue(pages == 21 && examples >= 9, pages + " pages, " + examples + " examples");
        assertTrue(problems.isEmpty(), String.join("\n", problems));
    }
}
