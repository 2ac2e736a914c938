package lagrange.sketch;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import lagrange.Neville;
import lagrange.view.plot.FunctionPlotView;
import lagrange.view.plot.PyramidCurves;
import org.junit.jupiter.api.Test;
import processing.data.JSONArray;
import processing.data.JSONObject;

class PyramidWindowTest {

    @Test
    void vShowsThePyramidTheArrowsMoveItAndPWritesItsTableau() throws Exception {
        try (RealWindow window = new RealWindow()) {
            // the pointer goes to (300, 300) with the first key, and the probe follows it there
            window.key("v");
            window.keyInPlace("Right");
            window.keyInPlace("Up");
            window.keyInPlace("p");

            JSONObject data = RealWindow.json(window.awaitPicture("P000.json"));
            BufferedImage image = RealWindow.image(window.awaitPicture("P000.jpg"));
            assertEquals(301, data.getDouble("probe"), "the pointer's x, then one step right");
            assertEquals(2, data.getInt("level"), "level 1, then one up");
            JSONArray constraints = data.getJSONArray("constraints");
            int n = data.getInt("n");
            double[] ts = new double[n];
            double[] ys = new double[n];
            for (int i = 0; i < n; i++) {
                ts[i] = constraints.getJSONObject(i).getDouble("t");
                ys[i] = constraints.getJSONObject(i).getDouble("y");
            }
            double[][] expected = Neville.tableau(ts, ys, 301);
            JSONArray tableau = data.getJSONArray("tableau");
            assertEquals(n, tableau.size());
            for (int j = 0; j < n; j++) {
                assertEquals(n - j, tableau.getJSONArray(j).size());
                for (int i = 0; i + j < n; i++) {
                    assertEquals(expected[j][i], tableau.getJSONArray(j).getDouble(i), 0, "entry " + j + ", " + i);
                }
            }
            double[] weights = Neville.weights(ts, 301);
            for (int i = 0; i < n; i++) {
                assertEquals(weights[i], data.getJSONArray("weights").getDouble(i), 0);
            }

            // the probe's line at t* = 301, and the apex's red dot on the curve, where the picture's view puts them
            int[] probe = RealWindow.inPicture(data, 301, 160);
            assertTrue(Pixels.near(image::getRGB, image.getWidth(), image.getHeight(), probe[0], probe[1], 1,
                    PyramidCurves.PROBE_COLOUR, Pixels.TOLERANCE), "the probe at t* = 301");
            int[] apex = RealWindow.inPicture(data, 301, expected[n - 1][0]);
            assertTrue(Pixels.close(image.getRGB(apex[0], apex[1] - 2), FunctionPlotView.RECURSIVE_COLOUR, Pixels.TOLERANCE)
                    && Pixels.close(image.getRGB(apex[0], apex[1] + 2), FunctionPlotView.RECURSIVE_COLOUR, Pixels.TOLERANCE),
                    "the apex's dot at P(t*)");
        }
    }
}
