package lagrange.view;

import java.util.List;
import lagrange.window.Layout;
import lagrange.draw.Canvas;
import lagrange.draw.Face;

/**
 * The column of panels: beside the stage in a wide window, a band below it in a square one.
 * Panels are stacked from the top at the column's own scale and clipped to it, so that none
 * ever reaches over the drawing. Where they need more room than the column has, the first that
 * does not fit shows what it can (a smaller form of it, or whole lines), and the column's last
 * line says that more follows and how to see it: nothing is cut off unsaid (issue 27, item 2).
 */
public final class Column {

    static final int RULE = 0xFFC0C0C0;
    /** Between the panels, and around them. */
    public static final float GAP = 8;
    /** The height of the line that says more follows, in column units: a 14-unit line and half a gap. */
    static final float NOTE = 22;
    static final int MORE_COLOUR = 0xFF8A3A00;
    /** Below the stage, a wide window has the room: the column then stands beside the drawing, as high as it. */
    static final String MORE_BELOW = "More below: a wider window shows the whole column";
    /** Beside the stage the column is as high as it gets: fewer panels give it room. */
    static final String MORE_BESIDE = "More below: hide a panel (e, v, h) to see the rest";

    private Column() {
    }

    /** The height {@code panels} need stacked in a column {@code width} units wide: 0 for none. */
    static float height(Canvas g, List<Panel> panels, float width) {
        if (panels.isEmpty()) {
            return 0;
        }
        float height = GAP;
        for (Panel panel : panels) {
            height += panel.height(g, width - 2 * GAP) + GAP;
        }
        return height;
    }

    /** Draws the column of {@code layout} with {@code panels} in it, the rule that parts it from the stage first. */
    static void draw(Canvas g, Layout layout, List<Panel> panels, Face note) {
        if (!layout.hasColumn()) {
            return;
        }
        float width = (float) layout.columnWidth();
        float height = (float) layout.columnHeight();
        g.pushMatrix();
        g.translate((float) layout.columnX(), (float) layout.columnY());
        g.scale((float) layout.columnScale());
        g.stroke(RULE); // on the frame's white ground
        g.strokeWeight(1);
        if (layout.wide()) {
            g.line(0, 0, 0, height);
        } else {
            g.line(0, 0, width, 0);
        }
        g.clip(0, 0, width, height);
        float inner = width - 2 * GAP;
        // all of them, or those that fit above the line that says more follows
        boolean all = height(g, panels, width) - GAP <= height;
        float room = all ? height : height - NOTE;
        float top = GAP;
        for (Panel panel : panels) {
            float needed = panel.height(g, inner);
            if (top + needed > room) { // a smaller form of it, or what fits in whole lines; then that more follows
                Panel smaller = panel.within(g, inner, room - top);
                float shown = panel.wholeLinesIn(g, inner, room - top);
                if (smaller != null) {
                    smaller.draw(g, GAP, top, inner);
                } else if (shown > 0) {
                    g.clip(0, top, width, shown);
                    panel.draw(g, GAP, top, inner);
                    g.clip(0, 0, width, height);
                }
                more(g, width, height, layout.wide(), note);
                break;
            }
            panel.draw(g, GAP, top, inner);
            top += needed + GAP;
        }
        g.noClip();
        g.popMatrix();
    }

    /** The column's last line, where more panels follow than it has room for: that there is more, and how to see it. */
    private static void more(Canvas g, float width, float height, boolean wide, Face note) {
        g.fill(MORE_COLOUR);
        g.textFont(note);
        g.textAlign(Canvas.LEFT, Canvas.BOTTOM);
        g.text(TextFit.shorten(g, wide ? MORE_BESIDE : MORE_BELOW, width - 2 * GAP), GAP, height - GAP / 2);
    }
}
