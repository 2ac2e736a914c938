package lagrange.view;

import java.io.File;
import java.util.Arrays;
import java.util.List;
import lagrange.mode.Area;
import lagrange.mode.Mode;
import lagrange.window.Layout;
import lagrange.draw.Canvas;
import lagrange.draw.Face;

/**
 * What every mode shows around its drawing: at the top the title, the author's name and picture,
 * which mode is on with the keys every mode shares, and the mode's status; at the bottom the
 * messages and the mode's help. Every line is fitted to its room ({@link TextFit}): beside the
 * picture a line ends where the picture begins, below it a line may use the whole width.
 */
public final class Header {

    public static final String AUTHOR_FILE = Author.AUTHOR_FILE;
    public static final String PICTURE_FILE = Author.PICTURE_FILE;
    public static final int PICTURE_WIDTH = 61;
    static final int PICTURE_HEIGHT = 76;
    static final int PICTURE_TOP = 6;
    /** The keys that do the same in every mode, on a line of their own. */
    static final String COMMON_KEYS = "p: snap  o: open  w: page  l: lesson";
    public static final int MESSAGE_COLOUR = 0xFFB00020;
    static final int MARGIN = 10;
    /** Baselines of the top lines: title, name, mode, and the status's three lines. */
    private static final int[] TOP_BASELINES = {21, 38, 55, 72, 89, 106};
    /** A status of one line beside the picture, and its notes (what is surprising now) below. */
    private static final int STATUS_LINES = 3;
    /** Below the last line's descenders. */
    public static final int TOP_BAND = 112;
    public static final int BOTTOM_BAND = 46;
    private static final int LINE = 16;
    /** The messages' band keeps this much light space above the help band. */
    private static final int MESSAGE_GAP = 4;
    static final int MAX_MESSAGE_LINES = 3;
    /** The help's lines: a mode's help has at most two. */
    private static final int HELP_LINES = 2;
    /** The smallest size, in stage units, the refusal of author.json is read in beside the picture. */
    static final float SMALLEST_PROBLEM = 11;
    /** Nearly opaque, so that a curve or path behind the text never crosses a word. */
    private static final int BAND_ALPHA = 235;

    /** The title, name and picture shown, and what went wrong reading them. */
    final Author author;
    private final Fonts fonts;

    /** Reads author.json and pic.jpg from {@code data}; each may be missing. */
    public Header(File data, Fonts fonts) {
        this(Author.read(data, PICTURE_WIDTH, PICTURE_HEIGHT), fonts);
    }

    /** The header of this author, on any surface. */
    public Header(Author author, Fonts fonts) {
        this.fonts = fonts;
        this.author = author;
    }

    public String title() {
        return author.title;
    }

    /**
     * The part of a window of this size that the header's bands and one message line leave
     * free, less {@code margin} on every side: where points stay whole and visible.
     */
    public static Area freeArea(int width, int height, double margin) {
        return new Area(margin, TOP_BAND + margin, width - margin,
                height - BOTTOM_BAND - LINE - MESSAGE_GAP - margin);
    }

    /**
     * The refusal of author.json as a panel of the column, where its line beside the picture
     * draws it smaller than {@link #SMALLEST_PROBLEM} units, too small to read from the back of
     * a room; else null. The line still shows it whole, so that a picture always says it.
     */
    Panel problemPanel(Canvas g) {
        if (author.authorProblem.isEmpty()) {
            return null;
        }
        g.textFont(fonts.text);
        Face fitted = TextFit.shrunk(g, fonts.text, author.authorProblem, lineWidth(g, 1));
        return fitted.size() >= SMALLEST_PROBLEM ? null : new MessagePanel(author.authorProblem, fonts.text);
    }

    /** The left edge of the picture's box in a window {@code width} wide. */
    static int pictureLeft(int width) {
        return width - MARGIN - PICTURE_WIDTH;
    }

    /**
     * Draws the header over a view's drawing, in stage units: mode {@code index} of {@code modes},
     * with the view's status and the mode's help, and {@code messages} (the mode's and the
     * sketch's own, such as a snap's result; "" for none) in the band above the help.
     */
    void draw(Canvas g, int index, int modes, View view, String messages) {
        draw(g, index, modes, view, messages, "");
    }

    /** As above; a lesson's {@code lessonLine} ("page 5 of 19: ...") stands in the mode's line when not "". */
    void draw(Canvas g, int index, int modes, View view, String messages, String lessonLine) {
        Mode mode = view.mode();
        g.textAlign(Canvas.LEFT, Canvas.BASELINE);
        g.textFont(fonts.heading);
        g.fill(0);
        g.text(TextFit.shorten(g, author.title, lineWidth(g, 0)), MARGIN, TOP_BASELINES[0]);
        g.textFont(fonts.text);
        boolean broken = !author.authorProblem.isEmpty();
        g.fill(broken ? MESSAGE_COLOUR : 0xFF000000);
        // the whole name, the last name too, however long, and the whole refusal: smaller rather than cut
        String nameLine = broken ? author.authorProblem : author.name;
        TextFit.shrunk(g, fonts.text, nameLine, lineWidth(g, 1));
        g.text(nameLine, MARGIN, TOP_BASELINES[1]);
        g.textFont(fonts.text);
        g.fill(0);
        String line = lessonLine.isEmpty() ? modeLine(index, modes, mode.name()) : lessonLine;
        g.text(TextFit.shorten(g, line, lineWidth(g, 2)), MARGIN, TOP_BASELINES[2]);
        g.fill(view.statusColour());
        int first = TOP_BASELINES.length - STATUS_LINES;
        List<String> status = statusLines(g, view.status());
        for (int i = 0; i < status.size(); i++) {
            g.text(status.get(i), MARGIN, TOP_BASELINES[first + i]);
        }
        drawPicture(g);
        drawMessages(g, messages);
        g.fill(0);
        g.textFont(fonts.text);
        g.textAlign(Canvas.LEFT, Canvas.BASELINE);
        String[] help = mode.help().split("\n");
        for (int i = 0; i < Math.min(help.length, HELP_LINES); i++) {
            g.text(TextFit.shorten(g, help[i], Layout.STAGE - 2 * MARGIN), MARGIN, Layout.STAGE - BOTTOM_BAND + LINE + i * LINE);
        }
    }

    /**
     * Clips g to the drawing area between the header's bands, in stage units: what a view draws
     * never lies under the header's text, which then needs no band of its own to hide it.
     */
    public static void clipToDrawingArea(Canvas g) {
        g.clip(0, TOP_BAND, Layout.STAGE, Layout.STAGE - TOP_BAND - BOTTOM_BAND);
    }

    /** The status as its lines show it, each fitted to its room, in the body font that must be set. */
    static List<String> statusLines(Canvas g, String status) {
        int first = TOP_BASELINES.length - STATUS_LINES;
        return TextFit.wrap(g, status, STATUS_LINES, lineWidth(g, first), lineWidth(g, first + 1), lineWidth(g, first + 2));
    }

    /** Which mode is on, and the keys every mode shares. */
    static String modeLine(int index, int modes, String name) {
        return (index + 1) + " of " + modes + " (TAB): " + name + "   " + COMMON_KEYS;
    }

    /** The room of top line {@code line}: up to the picture while beside it, else the whole width. */
    private static float lineWidth(Canvas g, int line) {
        boolean besidePicture = TOP_BASELINES[line] - g.textAscent() <= PICTURE_TOP + PICTURE_HEIGHT;
        return (besidePicture ? pictureLeft(Layout.STAGE) - MARGIN : Layout.STAGE - MARGIN) - MARGIN;
    }

    /** The author's picture at the top right, or a box that says why there is none. */
    private void drawPicture(Canvas g) {
        int left = pictureLeft(Layout.STAGE);
        if (author.picture != null) {
            int[] crop = author.crop;
            g.image(author.picture, crop[0], crop[1], crop[2], crop[3], left, PICTURE_TOP, PICTURE_WIDTH, PICTURE_HEIGHT);
            return;
        }
        g.stroke(120);
        g.strokeWeight(1);
        g.fill(240);
        g.rect(left, PICTURE_TOP, PICTURE_WIDTH, PICTURE_HEIGHT);
        g.fill(MESSAGE_COLOUR);
        g.textFont(fonts.small);
        g.textAlign(Canvas.CENTER, Canvas.CENTER);
        String[] lines = author.pictureProblem.split("\n");
        float top = PICTURE_TOP + PICTURE_HEIGHT / 2f - (lines.length - 1) * fonts.small.getSize() / 2f;
        for (int i = 0; i < lines.length; i++) {
            g.text(TextFit.shorten(g, lines[i], PICTURE_WIDTH - 4), left + PICTURE_WIDTH / 2f,
                    top + i * fonts.small.getSize());
        }
        g.textFont(fonts.text);
    }

    /**
     * The messages, wrapped to the width, on a band of their own that ends {@link #MESSAGE_GAP}
     * above the help band, so that no curve behind them hides a word and no line touches the help.
     */
    private static void drawMessages(Canvas g, String messages) {
        if (messages.isEmpty()) {
            return;
        }
        List<String> lines = TextFit.wrap(g, messages, MAX_MESSAGE_LINES, Layout.STAGE - 2 * MARGIN);
        int bottom = Layout.STAGE - BOTTOM_BAND;
        int top = bottom - LINE * lines.size() - MESSAGE_GAP;
        g.noStroke();
        g.fill(255, BAND_ALPHA);
        g.rect(0, top, Layout.STAGE, bottom - top);
        g.fill(MESSAGE_COLOUR);
        g.textAlign(Canvas.LEFT, Canvas.BASELINE);
        for (int i = 0; i < lines.size(); i++) {
            g.text(lines.get(i), MARGIN, top + LINE * (i + 1) - MESSAGE_GAP);
        }
    }

    /** The mode's message and the sketch's notice, one a line, leaving out those that are empty. */
    public static String messages(String... texts) {
        return String.join("\n", Arrays.stream(texts).filter(s -> s != null && !s.isEmpty()).toArray(String[]::new));
    }

    /** Whether the messages fit the one message line the stage keeps free; the body font must be set. */
    static boolean fitsOneMessageLine(Canvas g, String messages) {
        return TextFit.wrap(g, messages, 2, Layout.STAGE - 2 * MARGIN).size() == 1;
    }
}
