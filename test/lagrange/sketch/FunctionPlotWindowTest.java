package lagrange.sketch;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import lagrange.Neville;
import lagrange.view.plot.FunctionPlotView;
import org.junit.jupiter.api.Test;
import processing.data.JSONArray;
import processing.data.JSONObject;

class FunctionPlotWindowTest {

    @Test
    void draggingConstraintTwoAndPressingPSnapsTheMovedCurveBesideEarlierSnaps() throws Exception {
        try (RealWindow window = new RealWindow()) {
            byte[] earlier = {1, 2, 3};
            Files.write(window.pictures.resolve("P000.jpg"), earlier);

            // constraint 2 starts at (200, 200); the drag moves it by (+60, +50)
            window.drag(200, 200, 260, 250);
            window.key("p");

            Path picture = window.awaitPicture("P001.jpg");
            JSONObject data = RealWindow.json(window.awaitPicture("P001.json"));
            assertArrayEquals(earlier, Files.readAllBytes(window.pictures.resolve("P000.jpg")),
                    "an earlier snapshot must never be overwritten");

            assertEquals("function plot", data.getString("mode"));
            assertEquals(5, data.getInt("n"));
            assertEquals("recursive", data.getString("method"));
            JSONArray constraints = data.getJSONArray("constraints");
            double[] ts = new double[constraints.size()];
            double[] ys = new double[constraints.size()];
            for (int i = 0; i < ts.length; i++) {
                ts[i] = constraints.getJSONObject(i).getDouble("t");
                ys[i] = constraints.getJSONObject(i).getDouble("y");
            }
            assertArrayEquals(new double[] {10, 100, 260, 400, 590}, ts, 0);
            assertArrayEquals(new double[] {500, 300, 250, 400, 300}, ys, 0);

            BufferedImage image = RealWindow.image(picture);
            assertEquals(Sketch.SIZE, image.getWidth());
            int column = 330;
            int moved = (int) Math.round(Neville.iterative(ts, ys, column));
            int before = (int) Math.round(Neville.iterative(
                    new double[] {10, 100, 200, 400, 590}, new double[] {500, 300, 200, 400, 300}, column));
            assertTrue(Math.abs(moved - before) > 20, "the drag must move the curve where it is checked");
            assertTrue(Pixels.near(image::getRGB, image.getWidth(), image.getHeight(), column, moved, 2,
                    FunctionPlotView.RECURSIVE_COLOUR, Pixels.TOLERANCE),
                    "the red curve passes through the moved polynomial");
            assertFalse(Pixels.near(image::getRGB, image.getWidth(), image.getHeight(), column, before, 2,
                    FunctionPlotView.RECURSIVE_COLOUR, Pixels.TOLERANCE), "the curve left where it was before the drag");
            assertTrue(Pixels.close(image.getRGB(260 + 6, 250), 0xFFFFFFFF, Pixels.TOLERANCE),
                    "a white disk stands at the moved constraint");
            assertTrue(Pixels.near(image::getRGB, image.getWidth(), image.getHeight(), 260, 240, 1, 0xFF000000,
                    Pixels.TOLERANCE), "with its black rim");
        }
    }
}
