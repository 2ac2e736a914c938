package lagrange.sketch;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import lagrange.view.Header;
import org.junit.jupiter.api.Test;

/** In the real window: 'P' snaps like 'p', and no picture shows the notice of the snap before it. */
class SnapshotsWindowTest {

    /** Pixels of the message colour in the rows just above the help band, where a notice is written. */
    private static int noticePixels(BufferedImage image) {
        int count = 0;
        int bottom = image.getHeight() - Header.BOTTOM_BAND;
        for (int y = bottom - 40; y < bottom; y++) {
            for (int x = 0; x < image.getWidth(); x++) {
                count += Pixels.close(image.getRGB(x, y), Header.MESSAGE_COLOUR, Pixels.TOLERANCE) ? 1 : 0;
            }
        }
        return count;
    }

    @Test
    void aSnapRightAfterAnotherShowsNoNoticeAndUpperCasePSnapsToo() throws Exception {
        try (RealWindow window = new RealWindow()) {
            window.key("Tab");
            window.key("Tab");
            window.click(150, 250);
            window.click(400, 250); // two keyframes: the animation has nothing to say
            window.key("p");
            window.awaitPicture("P000.jpg");
            window.key("shift+p");
            BufferedImage second = RealWindow.image(window.awaitPicture("P001.jpg"));
            assertEquals(0, noticePixels(second), "the notice of P000 is not in P001");
            assertTrue(window.listPictures().contains("P001.json"), window.listPictures().toString());
        }
    }
}
