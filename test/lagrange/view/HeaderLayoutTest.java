package lagrange.view;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import lagrange.animation.AnimationModel;
import lagrange.curve.SubdivisionCurve;
import lagrange.files.JsonObject;
import lagrange.mode.Mode;
import lagrange.plot.FunctionPlot;
import lagrange.sketch.Pixels;
import lagrange.view.animation.AnimationView;
import lagrange.view.curve.SubdivisionCurveView;
import lagrange.view.plot.FunctionPlotView;
import lagrange.window.Layout;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import processing.core.PGraphics;

/** Every text of the header stays in its room: never under the picture, never past the window. */
class HeaderLayoutTest {

    @TempDir
    Path data;

    /** A view that says what it is given, for texts longer than any mode's. */
    static View saying(String status, String message, String help) {
        Mode mode = new Mode() {
            public String name() {
                return "stub";
            }

            public String help() {
                return help;
            }

            public void press(double x, double y) {
            }

            public void drag(double x, double y) {
            }

            public void key(char key, double mouseX, double mouseY) {
            }

            public String message() {
                return message;
            }
        };
        return new View() {
            public Mode mode() {
                return mode;
            }

            public void draw(lagrange.draw.Canvas g) {
            }

            public String status() {
                return status;
            }

            public JsonObject snapshot() {
                return new JsonObject();
            }
        };
    }

    /** The longest status each mode can show, as far as its model gets there. */
    private static List<View> longestStatuses() {
        AnimationModel animation = new AnimationModel(Layout.STAGE, Layout.STAGE);
        for (int k = 0; k < 10; k++) {
            animation.press(30 + 60 * k, k % 2 == 0 ? 150 : 450);
            animation.release();
        }
        animation.key(' ', 0, 0);
        animation.advance(8.5); // off the window, size and colour overshooting, playing, keyframe 9 selected
        SubdivisionCurve curve = new SubdivisionCurve(Layout.STAGE, Layout.STAGE);
        for (int k = 0; k < 10; k++) {
            curve.press(50 + 50 * k, 200 + 20 * k);
            curve.release();
        }
        curve.press(100, 220);
        curve.drag(50, 200);
        curve.release();
        for (int k = 0; k < 8; k++) {
            curve.key('R', 0, 0);
        }
        FunctionPlot plot = new FunctionPlot(Layout.STAGE, Layout.STAGE);
        plot.key('4', 0, 0);
        String words = "a status of many words, longer than any mode writes, ".repeat(6);
        return List.of(new AnimationView(animation, Offscreen.FONTS, Layout.STAGE, Layout.STAGE),
                new SubdivisionCurveView(curve, Offscreen.FONTS), new FunctionPlotView(plot, Offscreen.FONTS),
                saying(words, words, words + "\n" + words), saying("x".repeat(300), "y".repeat(300), "z".repeat(300)));
    }

    private PGraphics drawHeader(View view, String notice) {
        PGraphics g = Offscreen.canvas();
        g.beginDraw();
        g.background(255);
        new Header(data.toFile(), Offscreen.FONTS).draw(Offscreen.on(g), 2, 3, view, Header.messages(view.mode().message(), notice));
        g.endDraw();
        g.loadPixels();
        return g;
    }

    /** Whether every pixel of the rectangle [x0, x1) x [y0, y1) is the white of the band over white. */
    private static boolean blank(PGraphics g, int x0, int y0, int x1, int y1) {
        for (int y = y0; y < y1; y++) {
            for (int x = x0; x < x1; x++) {
                if (!Pixels.close(Offscreen.pixel(g, x, y), 0xFFFFFFFF, Pixels.LOSSLESS_TOLERANCE)) {
                    return false;
                }
            }
        }
        return true;
    }

    @Test
    void aLongTitleNameAndStatusStayLeftOfThePictureAndInsideTheWindow() throws Exception {
        Files.writeString(data.resolve(Header.AUTHOR_FILE), new JsonObject()
                .put("title", "A title far too long for one line, ".repeat(5))
                .put("name", "N".repeat(Opener.MAX_MESSAGE)).toString()); // the longest name taken whole
        for (View view : longestStatuses()) {
            PGraphics g = drawHeader(view, "snapped pictures/P000.jpg and P000.json");
            int left = Header.pictureLeft(g.width);
            int pictureBottom = Header.PICTURE_TOP + Header.PICTURE_HEIGHT;
            String which = view.status();
            assertTrue(blank(g, left - Header.MARGIN + 2, 0, left - 1, pictureBottom), "between text and picture: " + which);
            assertTrue(blank(g, g.width - Header.MARGIN + 2, 0, g.width, Header.TOP_BAND), "right margin: " + which);
            assertTrue(blank(g, 0, 0, Header.MARGIN - 2, g.height), "left margin: " + which);
            assertTrue(blank(g, g.width - Header.MARGIN + 2, g.height - Header.BOTTOM_BAND - 60, g.width, g.height),
                    "right margin of the messages and help: " + which);
            assertTrue(!blank(g, Header.MARGIN, 5, left - Header.MARGIN, 24), "the title is drawn");
        }
    }

    @Test
    void messagesThatWrapKeepClearOfTheHelpAndTheHelpOfTheWindowsBottom() {
        String message = "a refusal that goes on and on, wrapping onto more lines than one, ".repeat(5);
        PGraphics g = drawHeader(saying("", message, "help, line one\nhelp, line two"), "");
        int bandTop = g.height - Header.BOTTOM_BAND;
        int lowestMessageRow = -1;
        for (int y = 0; y < g.height; y++) {
            for (int x = 0; x < g.width; x++) {
                if (Pixels.close(Offscreen.pixel(g, x, y), Header.MESSAGE_COLOUR, 40)) {
                    lowestMessageRow = y;
                }
            }
        }
        assertTrue(lowestMessageRow > bandTop - 30, "the message is drawn, just above the help: " + lowestMessageRow);
        assertTrue(lowestMessageRow <= bandTop - 3, "at least 3 pixels above the help band: " + lowestMessageRow);
        assertTrue(blank(g, 0, bandTop, g.width, bandTop + 3), "the help's first letters start below its band's top");
        assertTrue(!blank(g, 0, bandTop + 3, g.width, g.height), "the help is drawn");
        assertTrue(blank(g, 0, g.height - 3, g.width, g.height), "and ends above the window's bottom");
    }

    @Test
    void theModeLineSaysTheKeysEveryModeSharesAndFitsBesideThePicture() {
        assertTrue(Header.modeLine(2, 3, "animation").equals(
                "3 of 3 (TAB): animation   p: snap  o: open  w: page  l: lesson"),
                Header.modeLine(2, 3, "animation"));
        PGraphics g = Offscreen.canvas();
        g.beginDraw();
        Offscreen.on(g).textFont(Offscreen.FONTS.text);
        for (String name : new String[] {"function plot", "curve by subdivision", "animation", "function samples"}) {
            float width = g.textWidth(Header.modeLine(3, 4, name));
            assertTrue(width <= Header.pictureLeft(Layout.STAGE) - 2 * Header.MARGIN, name + ": " + width);
        }
        g.endDraw();
    }

    @Test
    void everyModesHelpFitsItsLinesInTheBodyFaceWithNothingCut() {
        List<Mode> modes = List.of(new FunctionPlot(Layout.STAGE, Layout.STAGE), new SubdivisionCurve(Layout.STAGE, Layout.STAGE),
                new AnimationModel(Layout.STAGE, Layout.STAGE), new lagrange.samples.FunctionSamples(OpenerTest.area()));
        PGraphics g = Offscreen.canvas();
        g.beginDraw();
        Offscreen.on(g).textFont(Offscreen.FONTS.text);
        for (Mode mode : modes) {
            for (String line : mode.help().split("\n")) {
                assertTrue(g.textWidth(line) <= Layout.STAGE - 2 * Header.MARGIN, mode.name() + ": " + g.textWidth(line) + ": " + line);
            }
        }
        g.endDraw();
    }

    @Test
    void everyModesLongestStatusShowsWholeInItsThreeLines() {
        PGraphics g = Offscreen.canvas();
        g.beginDraw();
        Offscreen.on(g).textFont(Offscreen.FONTS.text);
        AnimationModel local = new AnimationModel(Layout.STAGE, Layout.STAGE);
        for (int k = 0; k < 10; k++) {
            local.press(30 + 60 * k, k % 2 == 0 ? 120 : 500);
            local.release();
        }
        local.key('g', 0, 0);
        local.key(' ', 0, 0);
        local.advance(8.5);
        List<View> views = new java.util.ArrayList<>(longestStatuses().subList(0, 3));
        views.add(new AnimationView(local, Offscreen.FONTS, Layout.STAGE, Layout.STAGE));
        for (View view : views) {
            List<String> lines = Header.statusLines(Offscreen.on(g), view.status());
            String shown = String.join("\n", lines);
            assertTrue(!shown.contains(TextFit.ELLIPSIS), "nothing cut: " + shown);
            assertTrue(shown.replaceAll("\\s+", " ").equals(view.status().replaceAll("\\s+", " ")),
                    "every word shown: " + shown + " | " + view.status());
        }
        g.endDraw();
    }
}
