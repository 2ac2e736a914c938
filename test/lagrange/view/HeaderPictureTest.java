package lagrange.view;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.image.BufferedImage;
import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import lagrange.sketch.Console;
import lagrange.sketch.Pixels;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import processing.core.PGraphics;

/** The author's picture fitted to its box, the words in its place, and a broken author.json said. */
class HeaderPictureTest {

    private static final int GREEN = 0xFF20A040;

    @TempDir
    Path data;

    private PGraphics drawHeader() {
        PGraphics g = Offscreen.canvas();
        g.beginDraw();
        g.background(255);
        // an unreadable picture makes Processing print a line, which is kept from the test's output
        Console.capture(() -> new Header(data.toFile(), Offscreen.FONTS)).value().draw(Offscreen.on(g), 0, 3,
                HeaderLayoutTest.saying("status", "", "help"), "");
        g.endDraw();
        g.loadPixels();
        return g;
    }

    @Test
    void theCropIsTheBoxsShapeCentred() {
        // 4000 x 1000 into 61 x 76: the full height and the middle 803 columns (1000 * 61 / 76 = 802.6)
        assertArrayEquals(new int[] {1598, 0, 803, 1000}, Author.centredCrop(4000, 1000, 61, 76));
        // 610 x 2000: the full width and the middle 760 rows
        assertArrayEquals(new int[] {0, 620, 610, 760}, Author.centredCrop(610, 2000, 61, 76));
        assertArrayEquals(new int[] {0, 0, 61, 76}, Author.centredCrop(61, 76, 61, 76));
    }

    @Test
    void aWidePictureIsCroppedToItsMiddleNotStretched() throws Exception {
        // red, green, blue quarters... the middle half green: a stretched picture would show red and blue
        BufferedImage wide = new BufferedImage(4000, 1000, BufferedImage.TYPE_INT_RGB);
        Graphics2D paint = wide.createGraphics();
        paint.setColor(Color.RED);
        paint.fillRect(0, 0, 1000, 1000);
        paint.setColor(new Color(GREEN));
        paint.fillRect(1000, 0, 2000, 1000);
        paint.setColor(Color.BLUE);
        paint.fillRect(3000, 0, 1000, 1000);
        paint.dispose();
        ImageIO.write(wide, "jpg", data.resolve(Header.PICTURE_FILE).toFile());
        PGraphics g = drawHeader();
        int left = Header.pictureLeft(g.width);
        for (int x = left + 1; x < left + Header.PICTURE_WIDTH - 1; x += 3) {
            for (int y = Header.PICTURE_TOP + 1; y < Header.PICTURE_TOP + Header.PICTURE_HEIGHT - 1; y += 3) {
                assertTrue(Pixels.close(Offscreen.pixel(g, x, y), GREEN, Pixels.TOLERANCE),
                        "green at " + x + ", " + y + ": " + Integer.toHexString(Offscreen.pixel(g, x, y)));
            }
        }
    }

    @Test
    void theWordsInPlaceOfAMissingPictureStayInItsBox() throws Exception {
        Files.writeString(data.resolve(Header.PICTURE_FILE), "not a picture");
        PGraphics g = drawHeader();
        int left = Header.pictureLeft(g.width);
        int inside = 0;
        for (int y = 0; y < Header.TOP_BAND; y++) {
            for (int x = left - Header.MARGIN; x < g.width; x++) {
                boolean words = Pixels.close(Offscreen.pixel(g, x, y), Header.MESSAGE_COLOUR, 40);
                boolean inBox = x > left && x < left + Header.PICTURE_WIDTH
                        && y > Header.PICTURE_TOP && y < Header.PICTURE_TOP + Header.PICTURE_HEIGHT;
                assertTrue(!words || inBox, "a word outside the box at " + x + ", " + y);
                inside += words ? 1 : 0;
            }
        }
        assertTrue(inside > 20, "the words are drawn: " + inside + " pixels");
    }

    @Test
    void aBrokenAuthorFileIsSaidInTheWindowAndOnTheConsole() throws Exception {
        Files.writeString(data.resolve(Header.AUTHOR_FILE), "{\"title\": \"My project\", \"name\": \"Ada\"");
        PrintStream console = System.err;
        ByteArrayOutputStream said = new ByteArrayOutputStream();
        Header header;
        try {
            System.setErr(new PrintStream(said, true, StandardCharsets.UTF_8));
            header = new Header(data.toFile(), Offscreen.FONTS);
        } finally {
            System.setErr(console);
        }
        String problem = header.author.authorProblem;
        assertTrue(problem.startsWith("data/author.json could not be read: "), problem);
        assertTrue(problem.length() > "data/author.json could not be read: ".length() + 5, "and why: " + problem);
        assertTrue(said.toString(StandardCharsets.UTF_8).contains(problem), "printed on the console too");
        assertEquals(Author.DEFAULT_TITLE, header.title());
        // the name's line says it, in the message colour
        PGraphics g = drawHeader();
        boolean red = false;
        for (int x = Header.MARGIN; x < 300 && !red; x++) {
            for (int y = 27; y < 42 && !red; y++) {
                red = Pixels.close(Offscreen.pixel(g, x, y), Header.MESSAGE_COLOUR, 40);
            }
        }
        assertTrue(red, "the problem is drawn where the name goes");
    }
}
