package lagrange.page;

import java.io.File;
import java.io.IOException;
import javax.imageio.ImageIO;
import javax.imageio.ImageReader;
import javax.imageio.stream.ImageInputStream;

/**
 * A picture's size in pixels, read from its header without decoding it. The page gives each
 * picture its width and height, so that the browser keeps its room while it loads and never
 * shows it wider than it is.
 *
 * @param width in pixels, at least 1
 * @param height in pixels, at least 1
 */
record ImageSize(int width, int height) {

    /** The size of the picture in {@code file}; null when it is missing or no picture Java reads. */
    static ImageSize of(File file) {
        try (ImageInputStream in = ImageIO.createImageInputStream(file)) {
            // a file ImageIO cannot open is a null stream, which getImageReaders refuses (an
            // IllegalArgumentException); a file no reader knows, none (a NoSuchElementException)
            ImageReader reader = ImageIO.getImageReaders(in).next();
            try {
                reader.setInput(in);
                return new ImageSize(reader.getWidth(0), reader.getHeight(0));
            } finally {
                reader.dispose();
            }
        } catch (IOException | RuntimeException unreadable) {
            return null;
        }
    }

    /** The HTML attributes {@code width="..." height="..."}. */
    String attributes() {
        return "width=\"" + width + "\" height=\"" + height + "\"";
    }
}
