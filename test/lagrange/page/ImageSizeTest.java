package lagrange.page;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Color;
import java.io.IOException;
import java.awt.image.BufferedImage;
import java.io.File;
import java.nio.file.Files;
import java.util.List;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;

/** A picture's size from its header; null for what is no picture. */
class ImageSizeTest {

    @Test
    void readsTheSizeOfAJpegAndOfThePictureTheSketchShips() throws IOException {
        try (PageFolder folder = new PageFolder()) {
            PageFolder.jpeg(folder.data.resolve("pic.jpg"), 37, 91, Color.RED, Color.RED, Color.RED, Color.RED);
            assertEquals(new ImageSize(37, 91), ImageSize.of(folder.data.resolve("pic.jpg").toFile()));
        }
        assertEquals(new ImageSize(144, 180), ImageSize.of(new java.io.File("data/pic.jpg")));
        assertEquals("width=\"144\" height=\"180\"", new ImageSize(144, 180).attributes());
    }

    @Test
    void noSizeForWhatIsNoPicture() throws IOException {
        try (PageFolder folder = new PageFolder()) {
            Files.writeString(folder.data.resolve("pic.jpg"), "not a picture");
            assertNull(ImageSize.of(folder.data.resolve("pic.jpg").toFile()));
            Files.write(folder.data.resolve("cut.jpg"), new byte[] {(byte) 0xFF, (byte) 0xD8, (byte) 0xFF});
            assertNull(ImageSize.of(folder.data.resolve("cut.jpg").toFile()), "a JPEG cut before its size");
            assertNull(ImageSize.of(folder.data.resolve("missing.jpg").toFile()));
            assertNull(ImageSize.of(folder.data.toFile()), "a folder");
        }
    }

    @Test
    void onlyWhatEveryBrowserShowsIsAPicture() throws IOException {
        try (PageFolder folder = new PageFolder()) {
            BufferedImage image = new BufferedImage(20, 10, BufferedImage.TYPE_INT_RGB);
            for (String format : List.of("png", "gif", "bmp", "tiff")) {
                File file = folder.data.resolve("pic." + format).toFile();
                assertTrue(ImageIO.write(image, format, file), format);
                ImageSize size = ImageSize.of(file);
                assertEquals(format.equals("tiff") ? null : new ImageSize(20, 10), size, format);
            }
        }
    }
}
