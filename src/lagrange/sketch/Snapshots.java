package lagrange.sketch;

import java.io.File;
import lagrange.PictureNumbering;
import processing.core.PApplet;
import processing.data.JSONObject;

/**
 * 'p': the window as pictures/Pnnn.jpg and the data that made it as Pnnn.json, numbered past
 * every snapshot already in the folder, so no earlier one is ever overwritten.
 */
final class Snapshots {

    private final File folder;

    Snapshots(File folder) {
        this.folder = folder;
    }

    /** Saves the applet's last frame and {@code data}; returns what to tell the user. */
    String snap(PApplet applet, JSONObject data) {
        if (!folder.isDirectory() && !folder.mkdirs() || !folder.canWrite()) {
            return "cannot snap: " + folder + " cannot be written";
        }
        String[] names = folder.list();
        String base = PictureNumbering.baseName(PictureNumbering.next(names == null ? new String[0] : names));
        File picture = new File(folder, base + ".jpg");
        File json = new File(folder, base + ".json");
        applet.save(picture.getAbsolutePath());
        if (!picture.isFile()) {
            return "cannot snap: " + picture + " was not written";
        }
        if (!applet.saveJSONObject(data, json.getAbsolutePath())) {
            return "snapped " + picture.getName() + ", but " + json.getName() + " was not written";
        }
        return "snapped pictures/" + picture.getName() + " and " + json.getName();
    }
}
