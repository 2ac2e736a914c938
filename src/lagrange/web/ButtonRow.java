package lagrange.web;

import java.util.List;
import lagrange.view.Key;
import org.teavm.jso.JSBody;
import org.teavm.jso.JSFunctor;
import org.teavm.jso.JSObject;

/**
 * The row of buttons under the drawing for a finger or a pen ({@link TouchKeys}), outside the
 * canvas so that it covers nothing: shown once the page has been touched (or on a screen whose
 * pointer is a finger), and made again when the mode or the lesson changes. A button is pressed
 * without taking the keyboard's focus, so that the keys go on reaching the sketch.
 */
final class ButtonRow {

    /** Called with the index of the button pressed. */
    @JSFunctor
    interface Pressed extends JSObject {
        void pressed(int index);
    }

    private final Pressed pressed;
    private List<TouchKeys.Button> buttons = List.of();
    private boolean shown;

    ButtonRow(Pressed pressed) {
        this.pressed = pressed;
        shown = coarsePointer();
    }

    boolean shown() {
        return shown;
    }

    /** Shows the row from now on; true when it was hidden (the canvas then has less room). */
    boolean show() {
        boolean was = shown;
        shown = true;
        return !was;
    }

    /** Makes the buttons for this mode and lesson, if they are not these already. */
    void update(int mode, boolean lesson) {
        List<TouchKeys.Button> wanted = TouchKeys.of(mode, lesson);
        if (!wanted.equals(buttons)) {
            buttons = wanted;
            StringBuilder labels = new StringBuilder();
            for (TouchKeys.Button button : buttons) {
                labels.append(labels.length() == 0 ? "" : "\n").append(button.label());
            }
            make(labels.toString(), pressed);
        }
        display(shown);
    }

    Key key(int index) {
        return buttons.get(index).key();
    }

    /** The row's height in CSS pixels, 0 while hidden. */
    @JSBody(script = "var row = document.getElementById('keys'); return row ? row.getBoundingClientRect().height : 0;")
    static native double height();

    @JSBody(script = "return window.matchMedia('(pointer: coarse)').matches;")
    private static native boolean coarsePointer();

    @JSBody(params = "shown", script = "document.getElementById('keys').style.display = shown ? 'flex' : 'none';")
    private static native void display(boolean shown);

    @JSBody(params = {"labels", "pressed"}, script = "var row = document.getElementById('keys'); row.textContent = '';"
            + " labels.split('\\n').forEach(function (label, i) { var b = document.createElement('button');"
            + " b.type = 'button'; b.tabIndex = -1; b.textContent = label;"
            + " b.addEventListener('pointerdown', function (e) { e.preventDefault(); });"
            + " b.addEventListener('click', function (e) { e.preventDefault(); pressed(i); }); row.appendChild(b); });")
    private static native void make(String labels, Pressed pressed);
}
