package lagrange.web;

import java.util.IdentityHashMap;
import java.util.Map;
import lagrange.draw.Picture;
import org.teavm.jso.canvas.CanvasRenderingContext2D;
import org.teavm.jso.dom.html.HTMLDocument;
import org.teavm.jso.dom.html.HTMLImageElement;

/**
 * The pictures a page draws (the author's face), each decoded once by the browser from its
 * data URL. A data URL, not a file beside the page: a picture loaded from a file:// address
 * taints the canvas, which then can be neither read back nor saved as a PNG.
 */
final class Pictures {

    private final Map<Picture, HTMLImageElement> decoded = new IdentityHashMap<>();

    /**
     * Draws the part (sx, sy, sw, sh) of {@code picture} into the box; nothing until the browser
     * has decoded it (a frame or two after its first use), as the page draws every frame.
     */
    void draw(CanvasRenderingContext2D context, Picture picture, float sx, float sy, float sw, float sh,
            float x, float y, float width, float height) {
        HTMLImageElement image = decoded.get(picture);
        if (image == null) {
            image = (HTMLImageElement) HTMLDocument.current().createElement("img");
            image.setSrc(picture.dataUrl());
            decoded.put(picture, image);
        }
        if (image.getNaturalWidth() > 0) {
            context.drawImage(image, sx, sy, sw, sh, x, y, width, height);
        }
    }
}
