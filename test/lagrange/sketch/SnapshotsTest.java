package lagrange.sketch;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.File;
import java.nio.file.Files;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import lagrange.plot.FunctionPlot;
import lagrange.view.Offscreen;
import lagrange.view.plot.FunctionPlotView;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import processing.core.PGraphics;
import processing.data.JSONObject;

class SnapshotsTest {

    private static final lagrange.window.Layout DEFAULT = lagrange.window.Layout.of(600, 600, 0);

    @TempDir
    Path folder;

    private final PGraphics frame = Offscreen.render(
            new FunctionPlotView(new FunctionPlot(Sketch.SIZE, Sketch.SIZE), Offscreen.FONTS));
    private final lagrange.files.JsonObject data = new lagrange.files.JsonObject().put("mode", "test").put("n", 5);

    @Test
    void snapsArePictureAndDataNumberedOnePastTheHighest() throws Exception {
        Path pictures = folder.resolve("pictures");
        Snapshots snapshots = new Snapshots(pictures.toFile());
        assertEquals("snapped pictures/P000.jpg, P000.svg and P000.json", snapshots.snap(frame, data, DEFAULT, 1, "<svg/>"));
        assertEquals("snapped pictures/P001.jpg, P001.svg and P001.json", snapshots.snap(frame, data, DEFAULT, 1, "<svg/>"));
        BufferedImage picture = ImageIO.read(pictures.resolve("P001.jpg").toFile());
        assertEquals(Sketch.SIZE, picture.getWidth());
        assertEquals(5, JSONObject.parse(Files.readString(pictures.resolve("P001.json"))).getInt("n"));
    }

    @Test
    void anEarlierSnapIsNeverOverwritten() throws Exception {
        byte[] earlier = {42};
        Path pictures = Files.createDirectories(folder.resolve("pictures"));
        Files.write(pictures.resolve("P006.json"), earlier);
        Files.write(pictures.resolve("P002.jpg"), earlier);
        assertEquals("snapped pictures/P007.jpg, P007.svg and P007.json", new Snapshots(pictures.toFile()).snap(frame, data, DEFAULT, 1, "<svg/>"));
        assertArrayEquals(earlier, Files.readAllBytes(pictures.resolve("P006.json")));
        assertArrayEquals(earlier, Files.readAllBytes(pictures.resolve("P002.jpg")));
    }

    @Test
    void aFolderThatCannotBeMadeIsReportedNotThrown() throws Exception {
        File blocker = Files.writeString(folder.resolve("a-file"), "not a folder").toFile();
        String message = new Snapshots(new File(blocker, "pictures")).snap(frame, data, DEFAULT, 1, "<svg/>");
        assertTrue(message.startsWith("cannot snap"), message);
        message = new Snapshots(blocker).snap(frame, data, DEFAULT, 1, "<svg/>");
        assertTrue(message.startsWith("cannot snap"), message);
    }
}
