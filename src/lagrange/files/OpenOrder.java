package lagrange.files;

import java.io.File;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Comparator;
import java.util.List;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * The files 'o' steps through: the examples by name, then the snapshots newest first (the
 * highest number, as {@link lagrange.mode.PictureNumbering} gives them), then any other JSON in
 * pictures/ by name. The folders are listed again at each step, so a snap just made is next.
 */
public final class OpenOrder {

    private static final Pattern SNAPSHOT = Pattern.compile("P(\\d{1,9})\\.json");

    private OpenOrder() {
    }

    /** The JSON files of both folders in that order; a missing folder has none. */
    public static List<File> files(File examples, File pictures) {
        return files(json(examples, Comparator.comparing(File::getName)), pictures);
    }

    /** The given examples by name, then the JSON files of {@code pictures} in that order. */
    public static List<File> files(List<File> examples, File pictures) {
        List<File> files = new ArrayList<>(examples);
        files.sort(Comparator.comparing(File::getName));
        files.addAll(json(pictures, Comparator.comparingLong(OpenOrder::snapshotNumber).reversed()
                .thenComparing(File::getName)));
        return files;
    }

    /** The file after {@code last} in {@code files}, the first if {@code last} is null, gone or the last. */
    public static File next(List<File> files, File last) {
        if (files.isEmpty()) {
            throw new IllegalArgumentException("no files to open");
        }
        // a file not in the list is at -1, so the first comes next
        int at = last == null ? -1 : files.indexOf(last);
        return files.get((at + 1) % files.size());
    }

    private static List<File> json(File folder, Comparator<File> order) {
        File[] found = folder.listFiles((dir, name) -> name.endsWith(".json"));
        if (found == null) {
            return List.of();
        }
        return Arrays.stream(found).filter(File::isFile).sorted(order).toList();
    }

    /** A snapshot's number, -1 for any other name, which comes after every snapshot. */
    private static long snapshotNumber(File file) {
        Matcher m = SNAPSHOT.matcher(file.getName());
        return m.matches() ? Long.parseLong(m.group(1)) : -1;
    }
}
