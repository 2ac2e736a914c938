package lagrange.web;

import java.io.File;
import java.io.IOException;
import lagrange.draw.Face;
import lagrange.draw.Picture;
import lagrange.files.DataFiles;
import lagrange.view.Header;
import org.teavm.jso.dom.html.HTMLCanvasElement;
import org.teavm.jso.dom.html.HTMLDocument;

/**
 * The page's entry point: once the faces are loaded (so that the first frame's text is
 * measured in them), the bundled files are unpacked into the page's file system and the sketch
 * starts ({@link SketchPage}), or the reference frame does, for index.html?reference
 * ({@link ReferencePage}). Both note for tests and benchmarks, in {@code window.lagrange}, the
 * frames drawn, what each draw took, and when the first was drawn.
 */
public final class Page {

    /** The faces the views draw in, as CSS names them. */
    static final String FACES = String.join("|", new Face(Face.SANS, false, 14).css(),
            new Face(Face.SANS, true, 14).css(), new Face(Face.MONO, false, 14).css());
    /** The folder the page's files are unpacked into, its working folder: data/ and pictures/ in it. */
    static final File WORKING = new File("").getAbsoluteFile();

    private Page() {
    }

    public static void main(String[] args) {
        Surface surface = new Surface((HTMLCanvasElement) HTMLDocument.current().getElementById("stage"));
        Browser.whenFontsLoaded(FACES, () -> {
            try {
                Browser.note("unpacked", Bundle.unpack(WORKING));
            } catch (IOException unwritten) { // the sketch then names each missing file, as the desktop does
                Browser.noteText("problem", "the page's files were not unpacked: " + unwritten.getMessage());
            }
            if ("reference".equals(Browser.query())) {
                new ReferencePage(surface, face()).start();
            } else {
                new SketchPage(surface).start();
            }
        });
    }

    /** The bundled author's picture, for the reference frame; null when there is none. */
    private static Picture face() {
        File picture = new File(new File(WORKING, DataFiles.FOLDER), Header.PICTURE_FILE);
        try (java.io.InputStream in = new java.io.FileInputStream(picture)) {
            return Picture.of(in.readAllBytes());
        } catch (IOException missing) {
            return null;
        }
    }

    /** Notes the frame just drawn: how many so far, what it took, and, for the first, when. */
    static void drawn(int frames, double milliseconds) {
        Browser.noteDrawTime(milliseconds);
        if (frames == 1) { // from the start of the page's navigation, as performance.now() counts
            Browser.note("firstFrameMs", org.teavm.jso.browser.Performance.now());
        }
        Browser.note("frames", frames);
    }
}
