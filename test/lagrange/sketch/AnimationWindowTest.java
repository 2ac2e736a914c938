package lagrange.sketch;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import lagrange.Neville;
import lagrange.view.animation.AnimationView;
import org.junit.jupiter.api.Test;
import processing.data.JSONArray;
import processing.data.JSONObject;

class AnimationWindowTest {

    private static final int[][] CLICKS = {{100, 420}, {220, 200}, {360, 380}, {500, 220}};

    @Test
    void keyframesPlayedForAMomentAndPausedSnapTheBlendedDisk() throws Exception {
        try (RealWindow window = new RealWindow()) {
            window.key("Tab");
            window.key("Tab");
            for (int[] click : CLICKS) {
                window.click(click[0], click[1]);
            }
            window.key("0");
            window.key("space");
            Thread.sleep(1200);
            window.key("space");
            window.key("p");

            JSONObject data = RealWindow.json(window.awaitPicture("P000.json"));
            BufferedImage image = RealWindow.image(window.awaitPicture("P000.jpg"));
            assertEquals("animation", data.getString("mode"));
            assertFalse(data.getBoolean("playing"));
            double t = data.getDouble("time");
            assertTrue(t > 0.5 && t < 3, "it played for a moment from 0 s: t = " + t);
            JSONArray keyframes = data.getJSONArray("keyframes");
            assertEquals(CLICKS.length, keyframes.size());
            double[] times = new double[keyframes.size()];
            double[] xs = new double[times.length];
            double[] ys = new double[times.length];
            double[][] channels = new double[3][times.length];
            double[] angles = new double[times.length];
            for (int i = 0; i < times.length; i++) {
                JSONObject k = keyframes.getJSONObject(i);
                times[i] = k.getDouble("time");
                xs[i] = k.getDouble("x");
                ys[i] = k.getDouble("y");
                channels[0][i] = k.getDouble("red");
                channels[1][i] = k.getDouble("green");
                channels[2][i] = k.getDouble("blue");
                angles[i] = k.getDouble("angleRadians");
                assertEquals(i, times[i], 1e-12, "keyframes one second apart");
                assertEquals(CLICKS[i][0], xs[i]);
                assertEquals(CLICKS[i][1], ys[i]);
            }
            // the time marker stands on the timeline at t, and the animated disk in its blended
            // colour stands at the blended position (looked at across from its orientation mark)
            double angle = Neville.iterative(times, angles, t);
            int x = (int) Math.round(Neville.iterative(times, xs, t) - 8 * Math.cos(angle));
            int y = (int) Math.round(Neville.iterative(times, ys, t) - 8 * Math.sin(angle));
            int colour = 0xFF000000;
            for (double[] channel : channels) {
                colour = colour << 8 | (int) Math.round(Math.max(0, Math.min(255, Neville.iterative(times, channel, t))));
            }
            int now = (int) Math.round(lagrange.animation.Timeline.atBottom(image.getWidth(), image.getHeight()).x(t, 0, 3));
            assertTrue(Pixels.near(image::getRGB, image.getWidth(), image.getHeight(), now,
                    image.getHeight() - AnimationView.TIMELINE_FROM_BOTTOM + 8, 2, AnimationView.NOW_COLOUR,
                    Pixels.TOLERANCE), "the current time on the timeline");
            assertTrue(Pixels.close(image.getRGB(x, y), colour, 30), "the animated disk's blended colour: "
                    + Integer.toHexString(image.getRGB(x, y)) + ", expected " + Integer.toHexString(colour));
        }
    }
}
