package lagrange.web;

import org.teavm.jso.JSBody;
import org.teavm.jso.JSFunctor;
import org.teavm.jso.JSObject;
import org.teavm.jso.dom.html.HTMLElement;

/**
 * What TeaVM's browser APIs (0.16) do not declare, in one place, each a line of JavaScript: the
 * calls the page needs beyond them (pointer capture, fonts, the window's events, a note the tests
 * read). Every other class of the shell calls these by name, never writes JavaScript itself.
 */
final class Browser {

    /** A callback with no argument, for promises and events JSO has no type for. */
    @JSFunctor
    interface Callback extends JSObject {
        void run();
    }

    /** Called with a picture's size once the browser decoded it, or with 0 x 0 when it could not. */
    @JSFunctor
    interface SizeCallback extends JSObject {
        void decoded(int width, int height);
    }

    private Browser() {
    }

    /** Device pixels per CSS pixel now: it changes when the window moves to another screen or zooms. */
    @JSBody(script = "return window.devicePixelRatio || 1;")
    static native double devicePixelRatio();

    /** The window's inner size in CSS pixels, fractional where zoom makes it so. */
    @JSBody(script = "return document.documentElement.clientWidth;")
    static native double viewportWidth();

    @JSBody(script = "return document.documentElement.clientHeight;")
    static native double viewportHeight();

    /** Gives the keyboard to {@code element} (the canvas, after a press on it). */
    @JSBody(params = "element", script = "element.focus({preventScroll: true});")
    static native void focus(HTMLElement element);

    /** Shows {@code hash} ("#...") in the address bar without going there (no hashchange, no new history entry). */
    @JSBody(params = "hash", script = "history.replaceState(null, '', hash);")
    static native void replaceHash(String hash);

    /** Keeps the pointer's events on {@code element} until it is released, wherever it goes. */
    @JSBody(params = {"element", "pointerId"}, script = "try { element.setPointerCapture(pointerId); } catch (e) {}")
    static native void capturePointer(HTMLElement element, int pointerId);

    /**
     * Runs {@code then} once every face in {@code fonts} (CSS font shorthands, such as "14px
     * 'DejaVu Sans'", between '|') has loaded, or could not: the page draws with whatever it has then.
     */
    @JSBody(params = {"fonts", "then"}, script = "Promise.all(fonts.split('|').map(function (f) { return document.fonts.load(f); }))"
            + ".then(function () { then(); }, function () { then(); });")
    static native void whenFontsLoaded(String fonts, Callback then);

    /** Decodes the picture at {@code dataUrl} (a data URL, so nothing is fetched) and tells its size. */
    @JSBody(params = {"dataUrl", "then"}, script = "var image = new Image();"
            + " image.onload = function () { then(image.naturalWidth, image.naturalHeight); };"
            + " image.onerror = function () { then(0, 0); }; image.src = dataUrl;")
    static native void decodeSize(String dataUrl, SizeCallback then);

    /** Sets the element's CSS size, in CSS pixels. */
    @JSBody(params = {"element", "width", "height"}, script = "element.style.width = width + 'px';"
            + " element.style.height = height + 'px';")
    static native void cssSize(HTMLElement element, double width, double height);

    /** Adds how long the last frame's drawing took to the note's list, {@code window.lagrange.drawTimes}. */
    @JSBody(params = "milliseconds", script = "var note = (window.lagrange = window.lagrange || {});"
            + " (note.drawTimes = note.drawTimes || []).push(milliseconds);"
            + " if (note.drawTimes.length > 100000) { note.drawTimes.shift(); }")
    static native void noteDrawTime(double milliseconds);

    /** Calls {@code listener} on every resize of the window (and change of its zoom). */
    @JSBody(params = "listener", script = "window.addEventListener('resize', function () { listener(); });")
    static native void onResize(Callback listener);

    /**
     * Sets {@code name} of the page's note for tests and benchmarks, {@code window.lagrange}, to
     * {@code value}: the frames drawn, what the last took. Nothing of the page reads it.
     */
    @JSBody(params = {"name", "value"}, script = "(window.lagrange = window.lagrange || {})[name] = value;")
    static native void note(String name, double value);

    /** The stage's corner and scale in the canvas's CSS pixels, {@code window.lagrange.stage}, as the last frame laid it out. */
    @JSBody(params = {"x", "y", "scale"}, script = "(window.lagrange = window.lagrange || {}).stage = [x, y, scale];")
    static native void noteStage(double x, double y, double scale);

    /** Tells the browser's console, and the note's {@code problem}, what failed: the page goes on. */
    static void problem(Throwable failed) {
        StringBuilder text = new StringBuilder(failed.toString());
        for (StackTraceElement at : failed.getStackTrace()) {
            text.append("\n  at ").append(at);
        }
        noteText("problem", text.toString());
        consoleError(text.toString());
    }

    @JSBody(params = "text", script = "console.error(text);")
    private static native void consoleError(String text);

    /** The same note for a text. */
    @JSBody(params = {"name", "value"}, script = "(window.lagrange = window.lagrange || {})[name] = value;")
    static native void noteText(String name, String value);

    /** The part of the page's address after '?', without it; empty when there is none. */
    @JSBody(script = "return window.location.search.replace(/^\\?/, '');")
    static native String query();
}
