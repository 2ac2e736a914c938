package lagrange.page;

import java.io.File;
import java.io.IOException;
import java.util.Locale;
import java.util.Set;
import javax.imageio.ImageIO;
import javax.imageio.ImageReader;
import javax.imageio.stream.ImageInputStream;

/**
 * A picture's size in pixels, read from its header without decoding it. The page gives each
 * picture its width and height, so that the browser keeps its room while it loads and never
 * shows it wider than it is. Only the formats every browser shows count as pictures: a TIFF
 * that Java reads would be a broken image on the page.
 *
 * @param width in pixels, at least 1
 * @param height in pixels, at least 1
 */
record ImageSize(int width, int height) {

    /** What every browser shows, as ImageIO names the formats. */
    static final Set<String> SHOWN = Set.of("jpeg", "png", "gif", "bmp");

    /** The size of the picture in {@code file}; null when it is missing or no picture a browser shows. */
    static ImageSize of(File file) {
        try (ImageInputStream in = ImageIO.createImageInputStream(file)) {
            // a file ImageIO cannot open is a null stream, which getImageReaders refuses (an
            // IllegalArgumentException); a file no reader knows, none (a NoSuchElementException)
            ImageReader reader = ImageIO.getImageReaders(in).next();
            try {
                if (!SHOWN.contains(reader.getFormatName().toLowerCase(Locale.ROOT))) {
                    return null;
                }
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
