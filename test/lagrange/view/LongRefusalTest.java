package lagrange.view;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Collectors;
import lagrange.sketch.Console;
import lagrange.window.Layout;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * A long refusal of author.json is never cut (issue 27, item 11): it stands whole in the name's
 * line beside the picture, smaller where it must be, and where that is too small to read from
 * the back of a room the column holds it too, wrapped in the body's size.
 */
class LongRefusalTest {

    @TempDir
    Path data;

    @Test
    void aLongRefusalStandsWholeBesideThePictureAndReadableInTheColumn() throws Exception {
        Files.writeString(data.resolve(Header.AUTHOR_FILE), "{\"name\": \"Ada \\u00Q\"}");
        Header header = Console.capture(() -> new Header(data.toFile(), Offscreen.FONTS)).value();
        String refusal = header.author.authorProblem;
        assertEquals("data/author.json could not be read: it is not valid JSON at character 17: four hex digits"
                + " expected after \\u, not \"00Q\"\"", refusal, "whole, to its last character");
        Frame.Content content = new Frame.Content(new OpenerTest().views.get(0), 0, 4, "", List.of(), "");
        for (int[] size : new int[][] {{600, 600}, {1280, 720}, {1920, 1080}}) {
            DrawnScene drawn = new DrawnScene(size[0], size[1]);
            Frame frame = new Frame(header, Offscreen.FONTS);
            Layout layout = frame.layout(drawn, content);
            frame.draw(drawn, layout, content);
            String where = size[0] + " x " + size[1];
            List<DrawnScene.Text> whole = drawn.texts.stream().filter(t -> t.text().equals(refusal)).toList();
            assertEquals(1, whole.size(), where + ": the refusal whole on the name's line, nowhere cut");
            float pictureLeft = (float) (layout.stageX() + Header.pictureLeft(Layout.STAGE) * layout.scale());
            assertTrue(whole.get(0).right() <= pictureLeft, where + ": beside the picture, not under it");
            float columnTop = (float) layout.columnY();
            float columnLeft = (float) layout.columnX();
            String inColumn = drawn.texts.stream()
                    .filter(t -> layout.wide() ? t.left() >= columnLeft : t.top() >= columnTop)
                    .map(DrawnScene.Text::text).collect(Collectors.joining(" "));
            assertTrue(inColumn.startsWith(refusal), where + ": the column begins with the whole refusal: " + inColumn);
            for (DrawnScene.Text line : drawn.texts) {
                assertTrue(line.bottom() <= size[1] && line.right() <= size[0], where + ": inside the window: " + line);
            }
        }
    }

    @Test
    void aShortRefusalStaysOnItsLineInTheBodysSizeWithNoPanel() throws Exception {
        Files.writeString(data.resolve(Header.AUTHOR_FILE), "{\"name\": true}");
        Header header = Console.capture(() -> new Header(data.toFile(), Offscreen.FONTS)).value();
        DrawnScene drawn = new DrawnScene(600, 600);
        assertNull(header.problemPanel(drawn), "a line that reads as it is needs no panel");
        Frame.Content content = new Frame.Content(new OpenerTest().views.get(0), 0, 4, "", List.of(), "");
        Frame frame = new Frame(header, Offscreen.FONTS);
        Layout layout = frame.layout(drawn, content);
        assertEquals(0, layout.columnHeight(), "no band below the stage for it");
        frame.draw(drawn, layout, content);
        DrawnScene.Text line = drawn.textsWith("could not be read").get(0);
        assertEquals(header.author.authorProblem, line.text());
        assertTrue(line.pixels() >= Header.SMALLEST_PROBLEM, "at least " + Header.SMALLEST_PROBLEM + ": " + line.pixels());
    }
}
