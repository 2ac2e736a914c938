package lagrange.sketch;

import java.io.File;
import lagrange.Mode;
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
    static final int PICTURE_WIDTH = 72;
    static final int PICTURE_HEIGHT = 90;
    private static final int STATUS_BASELINE = 76;
    static final int TOP_BAND = 84;
    private static final int BOTTOM_BAND = 46;
    private static final int MARGIN = 10;
    private static final int MESSAGE_LINE = 16;
    private static final int MESSAGE_COLOUR = 0xFFB00020;

    final String title;
    final String name;
    private final PImage picture;
    private final String pictureProblem;
    private final Fonts fonts;

    /** Reads data/author.json and data/pic.jpg from the sketch's folder; each may be missing. */
    Header(PApplet applet, Fonts fonts) {
        this.fonts = fonts;
        JSONObject author = readAuthor(applet);
        title = author.getString("title", "Lagrange interpolation with Neville's algorithm");
        name = author.getString("name", "put your name in data/" + AUTHOR_FILE);
        File pictureFile = applet.dataFile(PICTURE_FILE);
        PImage image = pictureFile.isFile() ? applet.loadImage(pictureFile.getPath()) : null;
        picture = image != null && image.width > 0 ? image : null;
        pictureProblem = picture != null ? ""
                : pictureFile.isFile() ? "data/pic.jpg\nis unreadable" : "no picture:\nput one in\ndata/pic.jpg";
    }

    private static JSONObject readAuthor(PApplet applet) {
        File file = applet.dataFile(AUTHOR_FILE);
        if (file.isFile()) {
            try {
                JSONObject json = applet.loadJSONObject(file.getPath());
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
     * Draws the header over a view's drawing: mode {@code index} of {@code modes}, with the
     * view's status and the mode's help and message, and the sketch's own {@code notice} (such as a snap's result).
     */
    void draw(PGraphics g, int index, int modes, View view, String notice) {
        Mode mode = view.mode();
        int right = g.width - MARGIN;
        int pictureLeft = right - PICTURE_WIDTH;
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

        if (picture != null) {
            g.image(picture, pictureLeft, 6, PICTURE_WIDTH, PICTURE_HEIGHT);
        } else {
            g.stroke(120);
            g.fill(240);
            g.rect(pictureLeft, 6, PICTURE_WIDTH, PICTURE_HEIGHT);
            g.fill(MESSAGE_COLOUR);
            g.textAlign(PConstants.CENTER, PConstants.CENTER);
            g.text(pictureProblem, pictureLeft + PICTURE_WIDTH / 2f, 6 + PICTURE_HEIGHT / 2f);
        }

        g.textAlign(PConstants.LEFT, PConstants.BASELINE);
        String message = String.join("   ", nonEmpty(mode.message(), notice));
        if (!message.isEmpty()) {
            // on a band of its own, so that a curve behind it never hides a word; two lines if long
            int lines = g.textWidth(message) > g.width - 2 * MARGIN ? 2 : 1;
            int top = g.height - BOTTOM_BAND - MESSAGE_LINE * lines - 4;
            g.noStroke();
            g.fill(255, 210);
            g.rect(0, top, g.width, g.height - BOTTOM_BAND - top);
            g.fill(MESSAGE_COLOUR);
            g.text(message, MARGIN, top + 2, g.width - 2 * MARGIN, MESSAGE_LINE * lines + 4);
        }
        g.fill(0);
        g.text(mode.help(), MARGIN, g.height - BOTTOM_BAND + 4, g.width - 2 * MARGIN, BOTTOM_BAND - 4);
    }

    private static String[] nonEmpty(String... texts) {
        return java.util.Arrays.stream(texts).filter(s -> s != null && !s.isEmpty()).toArray(String[]::new);
    }
}
