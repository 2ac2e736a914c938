package lagrange.view.animation;

import java.util.List;
import lagrange.animation.AnimationModel;
import lagrange.animation.AnimationStatus;
import lagrange.animation.Keyframe;
import lagrange.animation.KeyframeBlend;
import lagrange.draw.Canvas;
import lagrange.mode.Decimals;
import lagrange.mode.Words;
import lagrange.view.Fonts;
import lagrange.view.NumberedDisk;
import lagrange.view.Panel;
import lagrange.view.TableRow;
import lagrange.view.TextFit;

/**
 * The keyframes, for the column beside the animation: what each attribute is blended through.
 * One row a keyframe (its number, time, position, radius, a swatch of its colour with the
 * channels, its angle in degrees), the selected one in the selection's blue, and the current
 * time, written above the table in the timeline mark's red and marked by a red rule under the
 * last keyframe it has reached. With no keyframes it says how to add one.
 */
final class KeyframesPanel implements Panel {

    static final float MARGIN = 6;
    static final float TITLE_LINE = 20;
    static final float LINE = 17;
    /** A keyframe's row: a line with room under its descenders for the red rule of the current time. */
    static final float ROW = 19;
    static final int NOTE_COLOUR = 0xFF6A6A6A;
    static final float SWATCH = 11;
    /** Where the columns start, as shares of the width: number, time, position, radius, swatch, channels, angle. */
    private static final float[] COLUMNS = {0, 0.06f, 0.2f, 0.42f, 0.51f, 0.55f, 0.85f};
    private static final String[] HEADS = {"", "t (s)", "x, y", "r", "", "colour", "angle"};
    private static final int SWATCH_COLUMN = 4;

    private final AnimationModel animation;
    private final Fonts fonts;

    KeyframesPanel(AnimationModel animation, Fonts fonts) {
        this.animation = animation;
        this.fonts = fonts;
    }

    /** The title, the time's line, and the heads with one row a keyframe, or the line that says how to add one. */
    @Override
    public float height(Canvas g, float width) {
        int keyframes = animation.keyframes().size();
        return MARGIN + TITLE_LINE + (keyframes == 0 ? LINE : 2 * LINE + ROW * keyframes) + MARGIN;
    }

    @Override
    public void draw(Canvas g, float left, float top, float width) {
        List<Keyframe> keyframes = animation.keyframes();
        float x = left + MARGIN;
        float room = width - 2 * MARGIN;
        g.textAlign(Canvas.LEFT, Canvas.TOP);
        g.textFont(fonts.heading);
        g.fill(0);
        g.text(TextFit.shorten(g, title(keyframes.size()), room), x, top + MARGIN);
        float y = top + MARGIN + TITLE_LINE;
        g.textFont(fonts.text);
        if (keyframes.isEmpty()) {
            g.fill(NOTE_COLOUR);
            g.text(TextFit.shorten(g, "click the drawing to add one (at most 10)", room), x, y);
            return;
        }
        g.fill(AnimationView.NOW_COLOUR);
        g.text(TextFit.shorten(g, "now t = " + AnimationStatus.seconds(animation.time()) + ", "
                + (animation.isPlaying() ? "playing" : "paused"), room), x, y);
        y += LINE;
        g.fill(NOTE_COLOUR);
        TableRow.draw(g, HEADS, COLUMNS, x, y, room);
        y += LINE;
        for (int i = 0; i < keyframes.size(); i++) {
            Keyframe k = keyframes.get(i);
            g.fill(i == animation.selected() ? NumberedDisk.SELECTED_COLOUR : 0xFF000000);
            TableRow.draw(g, row(i, k), COLUMNS, x, y, room);
            swatch(g, k, x + COLUMNS[SWATCH_COLUMN] * room, y);
            if (k.time() <= animation.time() && (i + 1 == keyframes.size() || keyframes.get(i + 1).time() > animation.time())) {
                g.stroke(AnimationView.NOW_COLOUR);
                g.strokeWeight(2);
                g.line(x, y + ROW - 1.5f, x + room, y + ROW - 1.5f);
                g.noStroke();
            }
            y += ROW;
        }
    }

    /** How many keyframes, and what blends them ('g'): "5 keyframes: global polynomial". */
    private String title(int keyframes) {
        if (keyframes == 0) {
            return "No keyframes yet";
        }
        if (keyframes == 1) {
            return "1 keyframe: standing still"; // as the status says: one pose blends nothing
        }
        return Words.count(keyframes, "keyframe") + ": " + (animation.scheme() == KeyframeBlend.Scheme.GLOBAL
                ? "global polynomial" : "local cubics");
    }

    /** Keyframe i's cells, the swatch's empty: its disk is drawn there. */
    private static String[] row(int i, Keyframe k) {
        return new String[] {Integer.toString(i), Decimals.fixed(k.time(), 2),
            "(" + Decimals.fixed(k.x(), 0) + ", " + Decimals.fixed(k.y(), 0) + ")", Decimals.fixed(k.radius(), 0),
            "", Decimals.fixed(k.red(), 0) + " " + Decimals.fixed(k.green(), 0) + " " + Decimals.fixed(k.blue(), 0),
            Decimals.fixed(k.degrees(), 0) + "\u00b0"};
    }

    /** A disk of the keyframe's colour in its cell, outlined as its disk is on the stage. */
    private static void swatch(Canvas g, Keyframe k, float left, float top) {
        g.stroke(0);
        g.strokeWeight(1);
        g.fill((float) k.red(), (float) k.green(), (float) k.blue(), 255);
        g.ellipse(left + SWATCH / 2, top + LINE / 2 - 1, SWATCH, SWATCH);
        g.noStroke();
    }
}
