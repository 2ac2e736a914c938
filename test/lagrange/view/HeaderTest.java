package lagrange.view;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import lagrange.files.ReadProblem;
import lagrange.plot.FunctionPlot;
import lagrange.sketch.Console;
import lagrange.sketch.Pixels;
import lagrange.view.plot.FunctionPlotView;
import lagrange.window.Layout;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import processing.awt.PGraphicsJava2D;
import processing.core.PGraphics;

class HeaderTest {

    @TempDir
    Path data;

    private Header header() {
        return new Header(data.toFile(), Offscreen.FONTS);
    }

    /** The header over an empty Part A, as the window draws it. */
    private static PGraphics draw(Header header) {
        PGraphicsJava2D g = Offscreen.canvas();
        g.beginDraw();
        g.background(255);
        header.draw(Offscreen.on(g), 0, 3, new FunctionPlotView(new FunctionPlot(Layout.STAGE, Layout.STAGE), Offscreen.FONTS), "");
        g.endDraw();
        g.loadPixels();
        return g;
    }

    @Test
    void titleNameAndPictureComeFromTheDataFolder() throws Exception {
        Files.writeString(data.resolve(Header.AUTHOR_FILE), "{\"title\": \"My project\", \"name\": \"Ada Lovelace\"}");
        Files.copy(Path.of("data", Header.PICTURE_FILE), data.resolve(Header.PICTURE_FILE));
        Header header = header();
        assertEquals("My project", header.author.title);
        assertEquals("Ada Lovelace", header.author.name);
        assertEquals("", header.author.pictureProblem);
        PGraphics g = draw(header);
        // the shipped picture's pale blue-grey background, at the top right
        int left = g.width - 10 - Header.PICTURE_WIDTH;
        assertTrue(Pixels.close(Offscreen.pixel(g, left + 4, 10), 0xFFDFE6EE, 12));
    }

    @Test
    void withoutFilesOfItsOwnTheDataFolderShowsTheBuiltInOnesFileByFile() throws Exception {
        Header header = header();
        assertEquals("A. Student", header.author.name, "the built-in author.json");
        assertEquals("", header.author.pictureProblem, "the built-in placeholder picture");
        Files.writeString(data.resolve(Header.AUTHOR_FILE), "{\"name\": \"Ada\"}");
        header = header();
        assertEquals("Ada", header.author.name);
        assertEquals("", header.author.pictureProblem, "a user's author.json hides not the placeholder picture");
        draw(header);
    }

    @Test
    void authorFieldsThatAreNotTextAreSaidAsABrokenFileIs() throws Exception {
        String[][] cases = {
            {"{\"name\": [\"x\"]}", "data/author.json could not be read: name must be text in quotes, not an array"},
            {"{\"title\": 3, \"name\": \"Ada\"}", "data/author.json could not be read: title must be text in quotes, not the number 3"},
            {"{\"name\": {\"first\": \"Ada\"}}", "data/author.json could not be read: name must be text in quotes, not an object"},
            {"{\"name\": true}", "data/author.json could not be read: name must be text in quotes, not true"},
        };
        for (String[] c : cases) {
            Files.writeString(data.resolve(Header.AUTHOR_FILE), c[0]);
            Console.Said<Header> said = Console.capture(this::header);
            assertEquals(c[1], said.value().author.authorProblem, c[0]);
            assertEquals(c[1] + System.lineSeparator(), said.printed());
            assertEquals(Author.DEFAULT_TITLE, said.value().title(), "nothing of a broken file is shown");
        }
        Files.writeString(data.resolve(Header.AUTHOR_FILE), "{\"name\": null, \"title\": \"T\"}");
        Header header = header();
        assertEquals("", header.author.authorProblem, "null is as absent");
        assertEquals("T", header.title());
        assertTrue(header.author.name.contains("data/author.json"), header.author.name);
        assertEquals("is not a JSON object {...}", assertThrows(ReadProblem.class,
                () -> Author.texts(java.util.List.of(), "name")).getMessage());
    }

    @Test
    void aNameTooLongToStandWholeIsRefusedNotCutAndATooLongTextByTheFilesBound() throws Exception {
        String name = "Ada ".repeat(50).strip();
        Files.writeString(data.resolve(Header.AUTHOR_FILE), "{\"name\": \"" + name + "\"}");
        assertEquals(name, header().author.name, "199 characters: whole");
        Files.writeString(data.resolve(Header.AUTHOR_FILE), "{\"name\": \"" + name + " Lovelace\"}");
        Console.Said<Header> refused = Console.capture(this::header);
        assertEquals("data/author.json could not be read: name is 208 characters long: at most 200 fit whole on a picture",
                refused.value().author.authorProblem);
        assertTrue(refused.value().author.name.contains("data/author.json"), "no name shown but the one that says where to put it");
        Files.writeString(data.resolve(Header.AUTHOR_FILE), "{\"name\": \"" + "Ada ".repeat(3000) + "\"}");
        Console.Said<Header> said = Console.capture(this::header);
        assertTrue(said.value().author.authorProblem.startsWith(
                "data/author.json could not be read: it has a text longer than 10,000 characters"),
                said.value().author.authorProblem);
        assertEquals(said.value().author.authorProblem + System.lineSeparator(), said.printed());
    }

    @Test
    void anUnreadablePictureOrAuthorFileIsReportedNotThrown() throws Exception {
        Files.writeString(data.resolve(Header.PICTURE_FILE), "this is no JPEG");
        Files.writeString(data.resolve(Header.AUTHOR_FILE), "{ not json");
        Console.Said<Header> said = Console.capture(this::header);
        Header header = said.value();
        assertTrue(said.printed().contains("data/author.json could not be read: it is not valid JSON"), said.printed());
        assertTrue(said.printed().contains("data/pic.jpg is no picture (a JPEG, PNG or GIF)"), said.printed());
        assertTrue(header.author.pictureProblem.contains("is not an\nimage"), header.author.pictureProblem);
        assertTrue(header.author.name.contains("data/author.json"));
        PGraphics g = draw(header);
        // the grey box that stands for the picture
        int left = g.width - 10 - Header.PICTURE_WIDTH;
        assertTrue(Pixels.close(Offscreen.pixel(g, left + 4, 10), 0xFFF0F0F0, 4));
    }

    @Test
    void theFreeAreaLeavesTheBandsAndTheMessageLineClear() {
        lagrange.mode.Area free = Header.freeArea(Layout.STAGE, Layout.STAGE, 10);
        PGraphics g = Offscreen.canvas();
        g.beginDraw();
        g.background(255);
        // a view that paints everything black, clipped as the frame clips views
        Header.clipToDrawingArea(Offscreen.on(g));
        g.noStroke();
        g.fill(0);
        g.rect(0, 0, Layout.STAGE, Layout.STAGE);
        g.noClip();
        FunctionPlot plot = new FunctionPlot(Layout.STAGE, Layout.STAGE);
        plot.key('9', 0, 0); // a message, so that the message line is drawn too
        new Header(data.toFile(), Offscreen.FONTS).draw(Offscreen.on(g), 0, 3,
                new FunctionPlotView(plot, Offscreen.FONTS), Header.messages(plot.message()));
        g.endDraw();
        g.loadPixels();
        // the free area, with its margin, stays black: no header text and no message over it
        for (int x = (int) free.left() - 10; x <= free.right() + 9; x += 5) {
            assertEquals(0xFF000000, Offscreen.pixel(g, x, (int) free.top() - 10), "top at x = " + x);
            assertEquals(0xFF000000, Offscreen.pixel(g, x, (int) free.bottom() + 9), "bottom at x = " + x);
        }
        assertTrue(Offscreen.pixel(g, 300, (int) free.top() - 11) != 0xFF000000, "the drawing area ends there");
        assertTrue(Offscreen.pixel(g, 300, (int) free.bottom() + 11) != 0xFF000000, "the message's band begins there");
    }

    @Test
    void aModesMessageAndTheSketchsNoticeAreDrawnAboveTheHelp() {
        FunctionPlot plot = new FunctionPlot(Layout.STAGE, Layout.STAGE);
        PGraphicsJava2D g = Offscreen.canvas();
        for (String notice : new String[] {"", "snapped pictures/P000.jpg and P000.json"}) {
            g.beginDraw();
            g.background(255);
            header().draw(Offscreen.on(g), 0, 3, new FunctionPlotView(plot, Offscreen.FONTS), Header.messages(plot.message(), notice));
            g.endDraw();
            g.loadPixels();
            assertEquals(notice.isEmpty() ? 0 : 1, rowsWithMessageColour(g, 520, 554), "one line for the notice");
        }
        plot.key('9', 0, 0);
        g.beginDraw();
        g.background(255);
        header().draw(Offscreen.on(g), 0, 3, new FunctionPlotView(plot, Offscreen.FONTS), Header.messages(plot.message(),
                "snapped pictures/P000.jpg"));
        g.endDraw();
        g.loadPixels();
        assertEquals(2, rowsWithMessageColour(g, 500, 554), "the mode's message and the notice, a line each");
    }

    /**
     * How many lines of text of the message colour lie between top and bottom: runs of rows that
     * hold it, apart by two blank rows or more (a thin descender's anti-aliasing can leave one
     * blank row inside a line; lines are 16 rows apart, their letters 14 high).
     */
    private static int rowsWithMessageColour(PGraphics g, int top, int bottom) {
        int runs = 0;
        int blankRows = 2;
        for (int y = top; y < bottom; y++) {
            boolean found = false;
            for (int x = 10; x < 400 && !found; x++) {
                found = Pixels.close(Offscreen.pixel(g, x, y), Header.MESSAGE_COLOUR, 40);
            }
            runs += found && blankRows >= 2 ? 1 : 0;
            blankRows = found ? 0 : blankRows + 1;
        }
        return runs;
    }

    @Test
    void theHeaderTextIsDarkOnItsLightBand() {
        PGraphics g = draw(header());
        // some pixel of the title's letters is dark: the text is drawn, over a light band
        boolean dark = false;
        for (int x = 10; x < 200 && !dark; x++) {
            for (int y = 8; y < 24 && !dark; y++) {
                dark = Pixels.close(Offscreen.pixel(g, x, y), 0xFF000000, 60);
            }
        }
        assertTrue(dark, "the title is drawn");
        assertTrue(Pixels.close(Offscreen.pixel(g, 300, 80), 0xFFFFFFFF, 10), "the band is light");
    }
}
