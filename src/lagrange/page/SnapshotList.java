package lagrange.page;

import lagrange.files.Json;
import lagrange.files.ReadProblem;
import java.io.File;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * The snapshots in pictures/, newest first: each picture Pnnn.jpg with the caption its Pnnn.json
 * gives. Only read, never written: the page links the files where they are. A picture whose JSON
 * is missing or broken is listed all the same, with a caption that says so.
 */
final class SnapshotList {

    /** A snapshot's picture, as 'p' names them (lagrange.mode.PictureNumbering). */
    private static final Pattern PICTURE = Pattern.compile("P(\\d{1,9})\\.jpg");

    /**
     * One snapshot.
     *
     * @param name the base name, such as P003
     * @param picture the picture's file name, P003.jpg
     * @param json the JSON's file name, or "" when there is no such file
     * @param caption what it shows, the first line the mode's summary
     * @param size the picture's size, null when it is no picture Java reads
     */
    record Entry(String name, String picture, String json, String svg, List<String> caption, ImageSize size) {
    }

    private SnapshotList() {
    }

    /** The snapshots of {@code folder}, highest number (the newest) first; none if it is not a folder. */
    static List<Entry> of(File folder) {
        String[] names = folder.list();
        List<Matcher> pictures = new ArrayList<>();
        for (String name : names == null ? new String[0] : names) {
            Matcher m = PICTURE.matcher(name);
            if (m.matches() && new File(folder, name).isFile()) {
                pictures.add(m);
            }
        }
        // the number decides; of P7.jpg and P007.jpg (both 7), the name, so that the order is always the same
        pictures.sort(Comparator.comparing((Matcher m) -> Integer.parseInt(m.group(1)))
                .thenComparing(m -> m.group(0)).reversed());
        List<Entry> entries = new ArrayList<>();
        for (Matcher m : pictures) {
            entries.add(entry(folder, m.group(0)));
        }
        return entries;
    }

    private static Entry entry(File folder, String picture) {
        String name = picture.substring(0, picture.length() - ".jpg".length());
        ImageSize size = ImageSize.of(new File(folder, picture));
        String svg = new File(folder, name + ".svg").isFile() ? name + ".svg" : "";
        File json = new File(folder, name + ".json");
        if (!json.isFile()) {
            return new Entry(name, picture, "", svg,
                    List.of("no " + json.getName() + " beside this picture, so what it shows is unknown"), size);
        }
        try {
            Object tree = Json.read(json);
            return new Entry(name, picture, json.getName(), svg, Caption.of(tree), size);
        } catch (ReadProblem unreadable) {
            return new Entry(name, picture, json.getName(), svg, List.of(json.getName() + " could not be read ("
                    + unreadable.getMessage() + "), so what it shows is unknown"), size);
        }
    }
}
