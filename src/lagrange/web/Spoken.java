package lagrange.web;

import org.teavm.jso.JSBody;

/**
 * The page's words for a screen reader, which a test reads from the DOM too: the status line
 * and each message in hidden live regions (spoken as they change), the canvas's text
 * alternative, the page's title. Each is set as text, never as HTML, and only when it changed,
 * so that a reader is not made to repeat itself every frame.
 */
final class Spoken {

    private String status = "";
    private String message = "";
    private String label = "";
    private String title = "";

    void status(String text) {
        if (!text.equals(status)) {
            status = text;
            setText("status", text);
        }
    }

    void message(String text) {
        if (!text.equals(message)) {
            message = text;
            setText("message", text);
        }
    }

    void label(String text) {
        if (!text.equals(label)) {
            label = text;
            setLabel(text);
        }
    }

    void title(String text) {
        if (!text.equals(title)) {
            title = text;
            setTitle(text);
        }
    }

    @JSBody(params = {"id", "text"}, script = "document.getElementById(id).textContent = text;")
    private static native void setText(String id, String text);

    @JSBody(params = "text", script = "document.getElementById('stage').setAttribute('aria-label', text);")
    private static native void setLabel(String text);

    @JSBody(params = "text", script = "document.title = text;")
    private static native void setTitle(String text);
}
