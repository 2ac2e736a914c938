package lagrange.sketch;

import java.io.File;
import lagrange.Neville;
import lagrange.mode.Area;
import lagrange.mode.Mode;
import processing.core.PApplet;
import processing.core.PConstants;
import processing.core.PGraphics;
import processing.core.PImage;
import processing.data.JSONObject;

/**
 * What every mode shows around its drawing: the title, the author's name and picture (read from
 * data/, so a user makes the sketch theirs without touching code), which mode is on, a message
 * line, and the help line.
 */
final class Header {

    static final String AUTHOR_FILE = "author.json";
    static final String PICTURE_FILE = "pic.jpg";
    static final int PICTURE_WIDTH = 61;
    static final int PICTURE_HEIGHT = 76;
    private static final int STATUS_BASELINE = 76;
    private static final int TOP_BAND = 84;
    private static final int BOTTOM_BAND = 46;
    private static final int MARGIN = 10;
    private static final int MESSAGE_LINE = 16;
    static final int MESSAGE_COLOUR = 0xFFB00020;

    final String title;
    final String name;
    private final PImage picture;
    /** Why there is no picture, shown in its place; "" when there is one. */
    final String pictureProblem;
    private final Fonts fonts;

    /** Reads author.json and pic.jpg from {@code data}, with the applet's loaders; each may be missing. */
    Header(File data, PApplet applet, Fonts fonts) {
        this.fonts = fonts;
        JSONObject author = readAuthor(new File(data, AUTHOR_FILE), applet);
        title = author.getString("title", "Lagrange interpolation with Neville's algorithm");
        name = author.getString("name", "put your name in data/" + AUTHOR_FILE);
        File pictureFile = new File(data, PICTURE_FILE);
        PImage image = pictureFile.isFile() ? applet.loadImage(pictureFile.getAbsolutePath()) : null;
        picture = image != null && image.width > 0 ? image : null;
        pictureProblem = picture != null ? ""
                : pictureFile.isFile() ? "data/\npic.jpg\nis not an\nimage" : "no picture:\nput one\nin data/\npic.jpg";
    }

    private static JSONObject readAuthor(File file, PApplet applet) {
        if (file.isFile()) {
            try {
                JSONObject json = applet.loadJSONObject(file);
                if (json != null) {
                    return json;
                }
            } catch (RuntimeException unreadable) {
                // fall back to the defaults below, which tell the user where the file goes
            }
        }
        return new JSONObject();
    }

    /**
     * The part of a window of this size that the header's bands and the message line leave free,
     * less {@code margin} on every side: where points stay whole and visible.
     */
    static Area freeArea(int width, int height, double margin) {
        return new Area(margin, TOP_BAND + margin, width - margin,
                height - BOTTOM_BAND - MESSAGE_LINE - 4 - margin);
    }

    /**
     * Draws the header over a view's drawing: mode {@code index} of {@code modes}, with the
     * view's status and the mode's help and message, and the sketch's own {@code notice} (such
     * as a snap's result).
     */
    void draw(PGraphics g, int index, int modes, View view, String notice) {
        Mode mode = view.mode();
        g.noStroke();
        g.fill(255, 210);
        g.rect(0, 0, g.width, TOP_BAND);
        g.rect(0, g.height - BOTTOM_BAND, g.width, BOTTOM_BAND);

        g.fill(0);
        g.textAlign(PConstants.LEFT, PConstants.BASELINE);
        g.textFont(fonts.heading);
        g.text(title, MARGIN, 22);
        g.textFont(fonts.text);
        g.text(name, MARGIN, 40);
        g.text("mode " + (index + 1) + " of " + modes + ": " + mode.name() + "   (TAB: next mode)", MARGIN, 58);
        g.fill(view.statusColour());
        g.text(view.status(), MARGIN, STATUS_BASELINE);
        drawPicture(g);
        drawMessages(g, String.join("\n", nonEmpty(mode.message(), notice)));
        g.fill(0);
        g.textAlign(PConstants.LEFT, PConstants.BASELINE);
        g.text(mode.help(), MARGIN, g.height - BOTTOM_BAND + 4, g.width - 2 * MARGIN, BOTTOM_BAND - 4);
    }

    /** The author's picture at the top right, or a box that says why there is none. */
    private void drawPicture(PGraphics g) {
        int left = g.width - MARGIN - PICTURE_WIDTH;
        if (picture != null) {
            g.image(picture, left, 6, PICTURE_WIDTH, PICTURE_HEIGHT);
            return;
        }
        g.stroke(120);
        g.fill(240);
        g.rect(left, 6, PICTURE_WIDTH, PICTURE_HEIGHT);
        g.fill(MESSAGE_COLOUR);
        g.textAlign(PConstants.CENTER, PConstants.CENTER);
        g.text(pictureProblem, left + PICTURE_WIDTH / 2f, 6 + PICTURE_HEIGHT / 2f);
    }

    /**
     * The messages, one a line, on a band of their own above the help, so that a curve behind
     * them never hides a word; a message too long for one line gets two.
     */
    private static void drawMessages(PGraphics g, String messages) {
        if (messages.isEmpty()) {
            return;
        }
        int lines = 0;
        for (String line : messages.split("\n")) {
            lines += g.textWidth(line) > g.width - 2 * MARGIN ? 2 : 1;
        }
        int top = g.height - BOTTOM_BAND - MESSAGE_LINE * lines - 4;
        g.noStroke();
        g.fill(255, 210);
        g.rect(0, top, g.width, g.height - BOTTOM_BAND - top);
        g.fill(MESSAGE_COLOUR);
        g.textAlign(PConstants.LEFT, PConstants.BASELINE);
        g.text(messages, MARGIN, top + 2, g.width - 2 * MARGIN, MESSAGE_LINE * lines + 4);
    }

    private static String[] nonEmpty(String... texts) {
        return java.util.Arrays.stream(texts).filter(s -> s != null && !s.isEmpty()).toArray(String[]::new);
    }
}
