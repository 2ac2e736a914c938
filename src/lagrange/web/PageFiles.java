package lagrange.web;

import org.teavm.jso.JSBody;
import org.teavm.jso.JSFunctor;
import org.teavm.jso.JSObject;
import org.teavm.jso.dom.html.HTMLCanvasElement;

/**
 * The page's files, each way a browser has: a download (a link with a download name, clicked),
 * the file picker, a file dropped on the page, the clipboard, and the link's part after '#'.
 * A file read in the page comes to Java as its bytes in base64, so that none is changed on the way.
 */
final class PageFiles {

    /** Called with a file the user gave (picked or dropped): its name and its bytes in base64. */
    @JSFunctor
    interface Given extends JSObject {
        void file(String name, String base64);
    }

    /** Called with whether the clipboard took the text. */
    @JSFunctor
    interface Copied extends JSObject {
        void copied(boolean done);
    }

    /** Called with the link's new part after '#'. */
    @JSFunctor
    interface HashChanged extends JSObject {
        void changed(String hash);
    }

    /** At most this much of a file is read, beyond the most any file may be: the reader then refuses it by its size. */
    static final int MOST_READ = 10_000_000;

    private PageFiles() {
    }

    @JSBody(params = {"name", "type", "text"}, script = "var url = URL.createObjectURL(new Blob([text], {type: type}));"
            + " var a = document.createElement('a'); a.href = url; a.download = name; document.body.appendChild(a);"
            + " a.click(); a.remove(); setTimeout(function () { URL.revokeObjectURL(url); }, 60000);")
    static native void download(String name, String type, String text);

    /** The canvas's pixels as a PNG download (toBlob, so that a large canvas makes no huge data URL). */
    @JSBody(params = {"canvas", "name"}, script = "canvas.toBlob(function (blob) { var url = URL.createObjectURL(blob);"
            + " var a = document.createElement('a'); a.href = url; a.download = name; document.body.appendChild(a);"
            + " a.click(); a.remove(); setTimeout(function () { URL.revokeObjectURL(url); }, 60000); }, 'image/png');")
    static native void downloadPicture(HTMLCanvasElement canvas, String name);

    /**
     * Makes the page's file picker (for JSON) and its drop target (the whole page), each handing
     * the given file to {@code given}; {@link #pick} opens the picker.
     */
    @JSBody(params = {"most", "given"}, script = "function read(file) { var reader = new FileReader();"
            + " reader.onload = function () { var bytes = new Uint8Array(reader.result), s = '';"
            + " for (var i = 0; i < bytes.length; i += 8192) { s += String.fromCharCode.apply(null, bytes.subarray(i, i + 8192)); }"
            + " given(file.name, btoa(s)); }; reader.readAsArrayBuffer(file.slice(0, most)); }"
            + " var input = document.createElement('input'); input.type = 'file'; input.id = 'picker';"
            + " input.accept = '.json,application/json'; input.style.display = 'none'; document.body.appendChild(input);"
            + " input.addEventListener('change', function () { if (input.files.length > 0) { read(input.files[0]); }"
            + " input.value = ''; });"
            + " document.addEventListener('dragover', function (e) { e.preventDefault(); });"
            + " document.addEventListener('drop', function (e) { e.preventDefault();"
            + " if (e.dataTransfer && e.dataTransfer.files.length > 0) { read(e.dataTransfer.files[0]); } });")
    static native void listen(int most, Given given);

    @JSBody(script = "document.getElementById('picker').click();")
    static native void pick();

    /** Copies {@code text} to the clipboard, by the Clipboard API where the page may, else by a selected text area. */
    @JSBody(params = {"text", "then"}, script = "function old() { var t = document.createElement('textarea'); t.value = text;"
            + " document.body.appendChild(t); t.select(); var done = false; try { done = document.execCommand('copy'); } catch (e) {}"
            + " t.remove(); then(done); }"
            + " if (navigator.clipboard && navigator.clipboard.writeText) {"
            + " navigator.clipboard.writeText(text).then(function () { then(true); }, old); } else { old(); }")
    static native void copy(String text, Copied then);

    /** The page's address without its part after '#'. */
    @JSBody(script = "return location.href.replace(/#.*$/, '');")
    static native String address();

    /** The part after '#', without it ("" when none), as typed: not decoded. */
    @JSBody(script = "return location.hash.replace(/^#/, '');")
    static native String hash();

    @JSBody(params = "changed", script = "window.addEventListener('hashchange', function () {"
            + " changed(location.hash.replace(/^#/, '')); });")
    static native void onHashChange(HashChanged changed);
}
