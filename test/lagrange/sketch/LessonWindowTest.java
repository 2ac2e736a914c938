package lagrange.sketch;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.File;
import java.util.Arrays;
import lagrange.lesson.Lesson;
import lagrange.mode.PictureNumbering;
import org.junit.jupiter.api.Test;
import processing.data.JSONObject;

/**
 * The lecture's lesson in the real window, as a presenter's remote drives it: PAGE DOWN through
 * every page, a snap of each; PAGE UP back to the first, which comes back as written.
 */
class LessonWindowTest {

    @Test
    void pageDownThroughTheWholeLessonAndPageUpBackToTheFirstAsWritten() throws Exception {
        int pages = Lesson.pagesIn(new File("data", "lesson")).size();
        try (RealWindow window = new RealWindow("--lesson", "--size=1280x720")) {
            int[] before = null;
            JSONObject first = null;
            for (int page = 1; page <= pages; page++) {
                if (page == 1) {
                    window.key("p");
                } else {
                    window.keyInPlace("Next");
                    window.keyInPlace("p");
                }
                String name = PictureNumbering.baseName(page - 1);
                JSONObject data = RealWindow.json(window.awaitPicture(name + ".json"));
                BufferedImage picture = RealWindow.image(window.awaitPicture(name + ".jpg"));
                assertEquals(1280, picture.getWidth());
                assertEquals(720, picture.getHeight());
                JSONObject lesson = data.getJSONObject("lesson");
                assertEquals(page, lesson.getInt("page"), name);
                assertEquals(pages, lesson.getInt("pages"));
                assertFalse(lesson.getString("caption").isEmpty(), name + " has its caption");
                int[] pixels = picture.getRGB(0, 0, 1280, 720, null, 0, 1280);
                if (before != null) {
                    assertFalse(Arrays.equals(before, pixels), "page " + page + " differs from the one before");
                }
                before = pixels;
                if (page == 1) {
                    first = data;
                    window.keyInPlace("Return"); // the first page changed: it must come back as written
                    window.click(640, 400);
                }
            }
            window.keyInPlace("Next");
            for (int page = pages; page > 1; page--) {
                window.keyInPlace("Prior");
            }
            window.keyInPlace("p");
            JSONObject again = RealWindow.json(window.awaitPicture(PictureNumbering.baseName(pages) + ".json"));
            assertEquals(first.toString(), again.toString(), "stepping back gives the first page as written");
            assertTrue(again.getJSONObject("view").getDouble("scale") > 1, "the wide layout's stage, scaled up");
        }
    }
}
