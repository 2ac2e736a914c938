package lagrange.view;

import java.util.List;
import lagrange.window.Layout;
import lagrange.draw.Canvas;

/**
 * The column of panels: beside the stage in a wide window, a band below it in a square one.
 * Panels are stacked from the top at the column's own scale and clipped to it, so that none
 * ever reaches over the drawing.
 */
public final class Column {

    static final int RULE = 0xFFC0C0C0;
    /** Between the panels, and around them. */
    public static final float GAP = 8;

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
    static void draw(Canvas g, Layout layout, List<Panel> panels) {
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
        float top = GAP;
        for (Panel panel : panels) {
            float inner = width - 2 * GAP;
            panel.draw(g, GAP, top, inner);
            top += panel.height(g, inner) + GAP;
        }
        g.noClip();
        g.popMatrix();
    }
}
