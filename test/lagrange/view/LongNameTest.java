package lagrange.view;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import lagrange.window.Layout;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * A long name never loses the LAST name (issue 27, item 11): the lecture asks for the first and
 * LAST name on every picture, and the name line cut "Maria Anna ... Oppenheim…". It is drawn
 * whole, smaller where it must be, beside the picture and inside the window, at any size.
 */
class LongNameTest {

    @TempDir
    Path data;

    @Test
    void aLongNameIsDrawnWholeInASmallerSizeBesideThePicture() throws Exception {
        String name = "Maria Anna Sofia Katharina Elisabeth Wilhelmina von Oppenheim-Vandenberghe";
        Files.writeString(data.resolve(Header.AUTHOR_FILE), "{\"name\": \"" + name + "\"}");
        Header header = new Header(data.toFile(), Offscreen.FONTS);
        OpenerTest fresh = new OpenerTest();
        Frame.Content content = new Frame.Content(fresh.views.get(0), 0, 4, "", List.of(), "");
        for (int[] size : new int[][] {{600, 600}, {1920, 1080}, {400, 400}}) {
            DrawnScene drawn = new DrawnScene(size[0], size[1]);
            Frame frame = new Frame(header, Offscreen.FONTS);
            Layout layout = frame.layout(drawn, content);
            frame.draw(drawn, layout, content);
            List<DrawnScene.Text> lines = drawn.textsWith("Oppenheim");
            assertEquals(1, lines.size(), "one line: " + lines);
            DrawnScene.Text line = lines.get(0);
            assertEquals(name, line.text(), "the whole name, its last name too");
            float pictureLeft = (float) (layout.stageX() + Header.pictureLeft(Layout.STAGE) * layout.scale());
            assertTrue(line.right() <= pictureLeft && line.left() >= 0, size[0] + " x " + size[1] + ": from "
                    + line.left() + " to " + line.right() + ", the picture at " + pictureLeft);
            assertTrue(line.pixels() < Offscreen.FONTS.text.size() * layout.scale(), "smaller than the body text");
        }
    }

    @Test
    void aNameThatFitsKeepsTheBodysSize() throws Exception {
        Files.writeString(data.resolve(Header.AUTHOR_FILE), "{\"name\": \"Ada Lovelace\"}");
        Header header = new Header(data.toFile(), Offscreen.FONTS);
        OpenerTest fresh = new OpenerTest();
        Frame.Content content = new Frame.Content(fresh.views.get(0), 0, 4, "", List.of(), "");
        DrawnScene drawn = new DrawnScene(600, 600);
        Frame frame = new Frame(header, Offscreen.FONTS);
        frame.draw(drawn, frame.layout(drawn, content), content);
        assertEquals(Offscreen.FONTS.text.size(), drawn.textsWith("Ada Lovelace").get(0).pixels(), 1e-3);
    }
}
