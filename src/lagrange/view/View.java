package lagrange.view;

import java.util.List;
import lagrange.mode.Mode;
import lagrange.draw.Canvas;
import lagrange.files.JsonObject;

/** Draws one mode's model and tells what made the picture; it reads the model, never changes it. */
public interface View {

    /** The model this view draws, which the window's events go to. */
    Mode mode();

    /** Draws the mode below the header, in stage units (a {@link lagrange.window.Layout#STAGE} square). */
    void draw(Canvas g);

    /**
     * The panels that explain the drawing, top to bottom, for the column: {@code beside} the
     * stage in a wide window, or in a band below it, which the stage shrinks to make room for.
     */
    default List<Panel> panels(boolean beside) {
        return List.of();
    }

    /** One line of the mode's state (method, level, time...), written under the header. */
    String status();

    /** The colour of the status line, so that it can say which method draws. */
    default int statusColour() {
        return 0xFF000000;
    }

    /** The data that made the current picture, written beside each snapshot. */
    JsonObject snapshot();
}
