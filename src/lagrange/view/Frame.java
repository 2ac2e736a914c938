package lagrange.view;

import java.util.ArrayList;
import java.util.List;
import lagrange.window.Layout;
import lagrange.draw.Canvas;

/**
 * One frame of the window, as the window and the tests draw it: the stage (the mode's
 * view and the header, in stage units, scaled into the window and clipped to it) and the column
 * of panels beside or below it. What goes into the column is decided here: the view's panels
 * (unless hidden beside the stage), the lesson's, and in a wide window any message longer than
 * the stage's one message line.
 */
public final class Frame {

    /** The grey level every frame starts from: white, the ground of the stage and the column. */
    static final int BACKGROUND = 255;
    /** Around the stage and the column, where the window is not the shape of both. */
    static final int LETTERBOX = 0xFFE8E8E8;

    private final Header header;
    private final Fonts fonts;
    /** The stage's still part and header while a point is held: see {@link #drawHeld}. */
    private final StillLayer stage = new StillLayer();

    public Frame(Header header, Fonts fonts) {
        this.header = header;
        this.fonts = fonts;
    }

    /**
     * What one frame shows: the view of mode {@code index} of {@code modes}, the messages, in a
     * lesson its panels and its header line ("" when none), and whether 'h' hid the mode's
     * panels from a wide window's column.
     */
    public record Content(View view, int index, int modes, String messages, List<Panel> lesson, String lessonLine,
            boolean modePanelsHidden) {

        public Content(View view, int index, int modes, String messages, List<Panel> lesson, String lessonLine) {
            this(view, index, modes, messages, lesson, lessonLine, false);
        }

        Content(View view, int index, int modes, String messages, List<Panel> lesson) {
            this(view, index, modes, messages, lesson, "");
        }
    }

    /**
     * The panels of the column, top to bottom: the lesson's, the mode's (beside the stage, unless
     * 'h' hid them: then the line that says how to show them again), and a long message.
     */
    List<Panel> panels(Canvas g, Content content, boolean wide) {
        List<Panel> panels = new ArrayList<>();
        Panel problem = header.problemPanel(g);
        if (problem != null) { // first: what keeps the name off every picture until it is fixed
            panels.add(problem);
        }
        panels.addAll(content.lesson());
        boolean answerWaits = content.lesson().stream().anyMatch(Panel::withholdsWeights);
        if (wide && content.modePanelsHidden()) {
            panels.add(new HiddenPanelsHint(fonts.text));
        } else {
            for (Panel panel : content.view().panels(wide)) {
                panels.add(answerWaits ? panel.withoutWeights() : panel);
            }
        }
        if (wide && !stageMessage(g, content)) {
            panels.add(new MessagePanel(content.messages(), fonts.text));
        }
        return panels;
    }

    /** Whether the messages fit the stage's one message line; in a square window they always stay there. */
    private boolean stageMessage(Canvas g, Content content) {
        g.textFont(fonts.text);
        return content.messages().isEmpty() || Header.fitsOneMessageLine(g, content.messages());
    }

    /** The layout of a window of g's size for this content. */
    public Layout layout(Canvas g, Content content) {
        boolean wide = Layout.isWide(g.width(), g.height());
        float band = wide ? 0 : Column.height(g, panels(g, content, false), Layout.STAGE);
        return Layout.of(g.width(), g.height(), band);
    }

    /** Grey where neither the stage nor the column is: around both, and beside a stage narrower than its band. */
    private static void letterbox(Canvas g, Layout layout) {
        float left = (float) Math.min(layout.stageX(), layout.columnX());
        float top = (float) layout.stageY();
        float side = (float) (Layout.STAGE * layout.scale());
        float right = (float) Math.max(layout.stageX() + side,
                layout.hasColumn() ? layout.columnX() + layout.columnWidth() * layout.columnScale() : 0);
        float bottom = (float) Math.max(top + side,
                layout.hasColumn() ? layout.columnY() + layout.columnHeight() * layout.columnScale() : 0);
        g.noStroke();
        g.fill(LETTERBOX);
        g.rect(0, 0, g.width(), top);
        g.rect(0, bottom, g.width(), g.height() - bottom);
        g.rect(0, top, left, bottom - top);
        g.rect(right, top, g.width() - right, bottom - top);
        if (!layout.wide()) {
            g.rect(left, top, (float) layout.stageX() - left, side);
            g.rect((float) layout.stageX() + side, top, right - (float) layout.stageX() - side, side);
        }
    }

    /**
     * The stage of a view with a still part now (a point held in the pyramid): the still part
     * and the header from the {@link #stage} layer, the moving part drawn over it. With a
     * message the header is drawn over the moving part, as without the layer, since the
     * message's band lies over the drawing. Returns false, having drawn nothing, where there is
     * no still part or the layer cannot be copied.
     */
    private boolean drawHeld(Canvas g, Content content, String messages) {
        if (!(content.view() instanceof StillLayer.Parts parts)) {
            return false;
        }
        Object[] stillKey = parts.stillKey();
        if (stillKey == null) {
            return false;
        }
        boolean headerStill = messages.isEmpty();
        View view = content.view();
        // all the header draws from: the stage layer is drawn again whenever one of them changes
        Object[] key = {view, stillKey, headerStill, content.index(), content.modes(), content.lessonLine(),
            view.status(), view.statusColour(), view.mode().name(), view.mode().help()};
        g.clip(0, 0, Layout.STAGE, Layout.STAGE);
        boolean copied = stage.draw(g, 0, 0, Layout.STAGE, Layout.STAGE, key, layer -> {
            Header.clipToDrawingArea(layer);
            parts.drawStill(layer);
            if (headerStill) {
                layer.clip(0, 0, Layout.STAGE, Layout.STAGE);
                header.draw(layer, content.index(), content.modes(), view, "", content.lessonLine());
            }
            layer.noClip();
        });
        if (!copied) {
            return false;
        }
        Header.clipToDrawingArea(g);
        parts.drawMoving(g);
        if (!headerStill) {
            g.clip(0, 0, Layout.STAGE, Layout.STAGE);
            header.draw(g, content.index(), content.modes(), view, messages, content.lessonLine());
        }
        return true;
    }

    /** Draws the frame into g, laid out as {@code layout} says (computed for this content, or kept from a press). */
    public void draw(Canvas g, Layout layout, Content content) {
        // one fill of the whole window, the ground of the stage and the column; the letterbox
        // only where the window is not the shape of both (a fill is a pass over every pixel)
        g.background(BACKGROUND);
        letterbox(g, layout);
        g.pushMatrix();
        g.translate((float) layout.stageX(), (float) layout.stageY());
        g.scale((float) layout.scale());
        boolean inStage = !layout.wide() || stageMessage(g, content);
        String messages = inStage ? content.messages() : "";
        if (!drawHeld(g, content, messages)) {
            Header.clipToDrawingArea(g);
            content.view().draw(g);
            g.clip(0, 0, Layout.STAGE, Layout.STAGE);
            header.draw(g, content.index(), content.modes(), content.view(), messages, content.lessonLine());
        }
        g.noClip();
        g.popMatrix();
        Column.draw(g, layout, panels(g, content, layout.wide()), fonts.text);
    }
}
