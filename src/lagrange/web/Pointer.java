package lagrange.web;

import org.teavm.jso.JSProperty;
import org.teavm.jso.dom.events.Event;

/**
 * A pointer event (mouse, pen or finger), which TeaVM's browser APIs do not declare: the
 * fields the page reads, with the fractional client coordinates a touch screen gives.
 */
public interface Pointer extends Event {

    /** Which pointer: each finger on the screen has its own while it touches. */
    @JSProperty
    int getPointerId();

    /** "mouse", "pen" or "touch". */
    @JSProperty
    String getPointerType();

    /** The first finger down, or the mouse: a second finger is no second drag. */
    @JSProperty
    boolean getIsPrimary();

    /** In CSS pixels from the window's top left corner. */
    @JSProperty
    double getClientX();

    @JSProperty
    double getClientY();

    /** The button that changed (0 the main one), or -1 for a move. */
    @JSProperty
    int getButton();
}
