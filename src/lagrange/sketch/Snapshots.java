package lagrange.sketch;

import java.io.File;
import lagrange.mode.PictureNumbering;
import lagrange.window.Layout;
import processing.core.PGraphics;
import lagrange.files.JsonObject;

/**
 * 'p': the window as pictures/Pnnn.jpg, the same frame as a vector picture Pnnn.svg, and the
 * data that made it as Pnnn.json, numbered past
 * every snapshot already in the folder, so no earlier one is ever overwritten.
 */
final class Snapshots {

    private final File folder;

    Snapshots(File folder) {
        this.folder = folder;
    }

    /**
     * Saves the last frame drawn into {@code frame}, and {@code data} with where the stage lies
     * in the picture: picture pixel = view.x + view.scale * stage unit (likewise y), in the
     * picture's own pixels, so times the screen's {@code density}. Returns what to tell the user.
     */
    String snap(PGraphics frame, JsonObject data, Layout layout, int density, String svg) {
        data.put("view", new JsonObject()
                .put("x", layout.stageX() * density)
                .put("y", layout.stageY() * density)
                .put("scale", layout.scale() * density));
        if (!folder.isDirectory() && !folder.mkdirs() || !folder.canWrite()) {
            return "cannot snap: " + folder + " cannot be written";
        }
        String[] names = folder.list();
        if (names == null) {
            return "cannot snap: " + folder + " cannot be read, so its numbering is unknown";
        }
        int number = PictureNumbering.next(names);
        // a file made since the folder was listed (another window snapping) is passed, not replaced
        while (picture(number).exists() || json(number).exists()) {
            number++;
        }
        File picture = picture(number);
        File json = json(number);
        if (!frame.save(picture.getAbsolutePath()) || !picture.isFile()) {
            return "cannot snap: " + picture + " was not written";
        }
        File vector = new File(folder, PictureNumbering.baseName(number) + ".svg");
        try {
            java.nio.file.Files.writeString(vector.toPath(), svg);
        } catch (java.io.IOException | RuntimeException unwritten) {
            return "snapped " + picture.getName() + ", but " + vector.getName() + " was not written";
        }
        try {
            java.nio.file.Files.writeString(json.toPath(), data.toString());
        } catch (java.io.IOException | RuntimeException unwritten) {
            return "snapped " + picture.getName() + ", but " + json.getName() + " was not written";
        }
        return "snapped " + folder.getName() + "/" + picture.getName() + ", " + vector.getName() + " and " + json.getName();
    }

    private File picture(int number) {
        return new File(folder, PictureNumbering.baseName(number) + ".jpg");
    }

    private File json(int number) {
        return new File(folder, PictureNumbering.baseName(number) + ".json");
    }
}
