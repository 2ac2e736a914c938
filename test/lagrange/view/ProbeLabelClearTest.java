package lagrange.view;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.File;
import java.util.ArrayList;
import java.util.List;
import lagrange.lesson.Lesson;
import lagrange.lesson.LessonText;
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
            List<DrawnScene.Text> labels = drawn.textsWith("t* = ");
            for (DrawnScene.Text label : labels) {
                if (!label.text().startsWith("t* = ")) {
                    continue; // the pyramid's title, in the column
                }
                for (DrawnScene.Disk disk : drawn.disks) {
                    if (label.overlaps(disk.left(), disk.top(), disk.right(), disk.bottom())) {
                        problems.add(scene + " at " + size[0] + " x " + size[1] + ": a disk at (" + disk.left() + ", "
                                + disk.top() + ") on \"" + label.text() + "\"");
                    }
                }
            }
        }
    }

    @Test
    void noDiskLiesOnTheProbesLabelOnAnyLessonPageOrExample() {
        List<String> problems = new ArrayList<>();
        OpenerTest fresh = new OpenerTest();
        Opener opener = new Opener(new File("target/none"), new File("target/none"), fresh.views);
        Presenter presenter = new Presenter(Offscreen.FONTS);
        int probed = 0;
        for (Opener.Opened opened = presenter.start(Lesson.pagesIn(LessonText.LESSON), "lesson", opener);
                opened.view() >= 0; opened = presenter.step(1, opener)) {
            View view = fresh.views.get(opened.view());
            check(presenter.title(), new Frame.Content(view, opened.view(), 4, "", List.of(presenter.panel(view.mode())),
                    presenter.line()), problems);
            probed++;
        }
        File[] examples = new File("data/examples").listFiles((d, n) -> n.endsWith(".json"));
        for (File example : examples) {
            OpenerTest opened = new OpenerTest();
            int view = new Opener(new File("target/none"), new File("target/none"), opened.views).open(example).view();
            check(example.getName(), new Frame.Content(opened.views.get(view), view, 4, "", List.of()), problems);
        }
        assertTrue(probed == 21 && examples.length >= 9, probed + " pages, " + examples.length + " examples");
        assertTrue(problems.isEmpty(), String.join("\n", problems));
    }
}
