package lagrange.sketch;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.util.List;
import lagrange.mode.PictureNumbering;
import lagrange.view.DrawnScene;
import lagrange.view.TextRules;
import lagrange.window.Layout;
import processing.data.JSONObject;

/**
 * One 'p' in a real window, read back: the snapshot's JSON, its SVG as boxes in window pixels
 * ({@link SnapshotSvg}) and its JPEG, the window's own pixels. The JPEG is what ties the SVG to
 * the window: {@link #unseenTexts} names any text the SVG says is shown that the window did not
 * draw there, so that what a test concludes from the SVG holds for the window.
 */
record WindowSnap(String name, JSONObject data, SnapshotSvg svg, BufferedImage picture) {

    /** A text's colour is dark: every colour the views give text has a channel below this, and the grounds none. */
    private static final int INK = 140;

    /**
     * Presses 'p' and reads the snapshot once its JSON (written last) is there. The pointer is left
     * where it is (a move may move the probe), but for the window's first snap: keys reach the
     * window only with the pointer in it, so that one moves it in first.
     */
    static WindowSnap take(RealWindow window) throws IOException, InterruptedException {
        long before = window.listPictures().stream().filter(n -> n.endsWith(".json")).count();
        if (before == 0) {
            window.key("p");
        } else {
            window.keyInPlace("p");
        }
        String name = PictureNumbering.baseName((int) before);
        JSONObject data = RealWindow.json(window.awaitPicture(name + ".json"));
        return new WindowSnap(name, data, new SnapshotSvg(window.pictures.resolve(name + ".svg"), data),
                RealWindow.image(window.pictures.resolve(name + ".jpg")));
    }

    /** "P003, page 4 (The key idea for n = 3)", or the mode for a frame outside the lesson: a problem's place. */
    String scene() {
        JSONObject lesson = data.getJSONObject("lesson");
        String title = data.hasKey("title") ? " (" + data.getString("title") + ")" : "";
        return name + ", " + (lesson == null ? data.getString("mode") : "page " + lesson.getInt("page")) + title + ", "
                + picture.getWidth() + " x " + picture.getHeight();
    }

    /** The edges labels keep their margin from: the window's sides and, in a wide window, the divider where the column begins. */
    List<Float> edges() {
        JSONObject view = data.getJSONObject("view");
        float width = picture.getWidth();
        if (!Layout.isWide(picture.getWidth(), picture.getHeight())) {
            return List.of(0f, width);
        }
        return List.of(0f, width, (float) (view.getDouble("x") + Layout.STAGE * view.getDouble("scale")));
    }

    /** Whether some pixel inside {@code box} (shrunk by a pixel) is within {@link Pixels#TOLERANCE} of {@code rgb}. */
    boolean shows(DrawnScene.Text box, int rgb) {
        for (int y = (int) Math.ceil(box.top()) + 1; y < (int) box.bottom() - 1 && y < picture.getHeight(); y++) {
            for (int x = (int) Math.ceil(box.left()) + 1; x < (int) box.right() - 1 && x < picture.getWidth(); x++) {
                if (x >= 0 && y >= 0 && Pixels.close(picture.getRGB(x, y), rgb, Pixels.TOLERANCE)) {
                    return true;
                }
            }
        }
        return false;
    }

    /** The texts the SVG shows whole inside the window of which the JPEG has no dark pixel in the box. */
    List<String> unseenTexts() {
        return svg.texts.stream()
                .filter(t -> TextRules.isShown(t) && !t.text().isBlank() && t.left() >= 0 && t.top() >= 0
                        && t.right() <= picture.getWidth() && t.bottom() <= picture.getHeight() && !inked(t))
                .map(t -> scene() + ": \"" + t.text() + "\" is in the SVG, but the window drew no text there")
                .toList();
    }

    private boolean inked(DrawnScene.Text box) {
        for (int y = Math.max(0, (int) box.top()); y < Math.min(picture.getHeight(), (int) Math.ceil(box.bottom())); y++) {
            for (int x = Math.max(0, (int) box.left()); x < Math.min(picture.getWidth(), (int) Math.ceil(box.right())); x++) {
                int rgb = picture.getRGB(x, y);
                if (Math.min(rgb >> 16 & 0xFF, Math.min(rgb >> 8 & 0xFF, rgb & 0xFF)) < INK) {
                    return true;
                }
            }
        }
        return false;
    }
}
