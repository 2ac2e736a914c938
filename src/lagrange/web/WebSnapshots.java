package lagrange.web;

import java.io.File;
import java.io.FileOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import lagrange.files.JsonObject;
import lagrange.mode.PictureNumbering;
import lagrange.window.Layout;

/**
 * 'p' in the page: the frame as Pnnn.png, the data that made it as Pnnn.json and the same frame
 * as a vector picture Pnnn.svg, all downloaded, numbered on from the last snapshot taken in this page. Each JSON is also kept in
 * the page's pictures/ (in memory), as the desktop keeps its snapshots: so the numbering goes on
 * from them, and the next example key reaches them after the examples, as 'o' does on a desktop.
 */
public final class WebSnapshots {

    /** A snapshot to download: its files' base name (P000), its JSON text, its SVG, and what to tell the user. */
    public record Snap(String baseName, String json, String svg, String message) {

        public String pictureName() {
            return baseName + ".png";
        }

        public String jsonName() {
            return baseName + ".json";
        }

        public String svgName() {
            return baseName + ".svg";
        }
    }

    private final File folder;

    public WebSnapshots(File folder) {
        this.folder = folder;
    }

    /**
     * The snapshot of {@code data}, with where the stage lies in the picture: picture pixel =
     * view.x + view.scale * stage unit (likewise y), in the picture's own pixels, so times the
     * screen's {@code ratio} of device pixels to the page's.
     */
    public Snap snap(JsonObject data, Layout layout, double ratio, String svg) {
        data.put("view", new JsonObject()
                .put("x", layout.stageX() * ratio)
                .put("y", layout.stageY() * ratio)
                .put("scale", layout.scale() * ratio));
        String[] names = folder.list();
        int number = PictureNumbering.next(names == null ? new String[0] : names);
        String baseName = PictureNumbering.baseName(number);
        String json = data.toString();
        String kept = "";
        try {
            if (!folder.isDirectory() && !folder.mkdirs()) {
                throw new IOException("cannot make " + folder);
            }
            try (OutputStream out = new FileOutputStream(new File(folder, baseName + ".json"))) {
                out.write(json.getBytes(StandardCharsets.UTF_8));
            }
        } catch (IOException unwritten) {
            kept = " (not kept in the page: " + unwritten.getMessage() + ")";
        }
        return new Snap(baseName, json, svg, "downloaded " + baseName + ".png, " + baseName + ".json and " + baseName + ".svg" + kept);
    }
}
