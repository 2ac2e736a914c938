package lagrange.view;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;

/**
 * What issue 27 asks of the texts of a frame, whichever surface drew it: the offscreen tests
 * apply these rules to what {@link DrawnScene} records while a frame is drawn, the real-window
 * tests to what the window's snapshot SVG holds. Texts and disks are boxes in window pixels;
 * each rule returns what is wrong, one line a text, none when nothing is.
 */
public final class TextRules {

    /** No text smaller than this at the default size (item 2). */
    public static final float SMALLEST_PIXELS = 11;
    /** Java2D's text boxes are whole pixels; a box may reach this far past an edge it rests on. */
    static final float SLACK = 0.5f;
    /** The header's own margin, 8 units, less the pixel Java2D's text boxes may round by (item 5). */
    public static final float MARGIN = 6;
    /** How the column's last line begins when it has no room for all its panels. */
    public static final String MORE_FOLLOWS = "More below";
    /** How the probe's label begins on the stage (the pyramid's title in the column has it further in). */
    static final String PROBE_LABEL = "t* = ";

    private TextRules() {
    }

    /** Whether any of the text lies inside the clip it was drawn in, and it is not blank. */
    public static boolean isShown(DrawnScene.Text text) {
        float[] clip = text.clip();
        return !text.text().isBlank() && text.right() > clip[0] && text.left() < clip[2] && text.bottom() > clip[1]
                && text.top() < clip[3];
    }

    /** Whether the column's last line says that more follows than it shows. */
    public static boolean saysMoreFollows(List<DrawnScene.Text> texts) {
        return texts.stream().anyMatch(t -> isShown(t) && t.text().startsWith(MORE_FOLLOWS));
    }

    /**
     * Item 2: every text shown lies whole inside the window and its clip, none is smaller than
     * {@link #SMALLEST_PIXELS}, none lies under the line that says more follows.
     */
    public static List<String> wholeAndLargeEnough(String scene, List<DrawnScene.Text> texts, int width, int height) {
        List<String> problems = new ArrayList<>();
        for (DrawnScene.Text text : texts) {
            if (!isShown(text)) {
                continue;
            }
            float[] clip = text.clip();
            boolean whole = text.top() >= Math.max(0, clip[1]) - SLACK && text.bottom() <= Math.min(height, clip[3]) + SLACK
                    && text.left() >= Math.max(0, clip[0]) - SLACK && text.right() <= Math.min(width, clip[2]) + SLACK;
            if (!whole) {
                problems.add(scene + ": \"" + text.text() + "\" cut at " + box(text) + ", clip " + Arrays.toString(clip));
            }
            if (text.pixels() < SMALLEST_PIXELS - 1e-3) {
                problems.add(scene + ": \"" + text.text() + "\" at " + text.pixels() + " px");
            }
        }
        for (DrawnScene.Text more : texts) {
            if (!more.text().startsWith(MORE_FOLLOWS)) {
                continue;
            }
            for (DrawnScene.Text text : texts) {
                if (text != more && isShown(text) && text.overlaps(more.left(), more.top(), more.right(), more.bottom())) {
                    problems.add(scene + ": \"" + text.text() + "\" lies under the line that says more follows");
                }
            }
        }
        return problems;
    }

    /** Item 2: a text drawn but clipped away entirely (a panel's lines past its room) only where the column says more follows. */
    public static List<String> hiddenOnlyWhereMoreFollows(String scene, List<DrawnScene.Text> texts) {
        if (saysMoreFollows(texts)) {
            return List.of();
        }
        return texts.stream().filter(t -> !t.text().isBlank() && !isShown(t))
                .map(t -> scene + ": \"" + t.text() + "\" drawn out of sight at " + box(t) + ", and nothing says more follows")
                .toList();
    }

    /**
     * Item 5: every text shown keeps {@link #MARGIN} pixels from each of {@code edges} (the
     * window's sides, the divider), but for a point's number, centred on its disk: it stands
     * where the user put the point.
     */
    public static List<String> clearOfEdges(String scene, List<DrawnScene.Text> texts, List<DrawnScene.Disk> disks,
            List<Float> edges) {
        List<String> problems = new ArrayList<>();
        for (DrawnScene.Text text : texts) {
            if (!isShown(text) || onADisk(text, disks)) {
                continue;
            }
            for (float edge : edges) {
                float gap = Math.max(text.left() - edge, edge - text.right()); // negative: across it
                if (gap < MARGIN) {
                    problems.add(String.format(Locale.ROOT, "%s: \"%s\" %.1f px from the edge at x = %.0f", scene,
                            text.text(), gap, edge));
                }
            }
        }
        return problems;
    }

    private static boolean onADisk(DrawnScene.Text text, List<DrawnScene.Disk> disks) {
        float x = (text.left() + text.right()) / 2;
        float y = (text.top() + text.bottom()) / 2;
        return disks.stream().anyMatch(d -> x > d.left() && x < d.right() && y > d.top() && y < d.bottom());
    }

    /** Item 9: no disk (a dot at t*, a point) lies on the probe's label. */
    public static List<String> probeLabelClear(String scene, List<DrawnScene.Text> texts, List<DrawnScene.Disk> disks) {
        List<String> problems = new ArrayList<>();
        for (DrawnScene.Text label : probeLabels(texts)) {
            for (DrawnScene.Disk disk : disks) {
                if (label.overlaps(disk.left(), disk.top(), disk.right(), disk.bottom())) {
                    problems.add(scene + ": a disk at (" + disk.left() + ", " + disk.top() + ") on \"" + label.text() + "\"");
                }
            }
        }
        return problems;
    }

    /** The probe's labels among {@code texts}: "t* = 200, held" on the stage, not the pyramid's title that names t*. */
    public static List<DrawnScene.Text> probeLabels(List<DrawnScene.Text> texts) {
        return texts.stream().filter(t -> t.text().startsWith(PROBE_LABEL)).toList();
    }

    private static String box(DrawnScene.Text text) {
        return String.format(Locale.ROOT, "(%.1f, %.1f)-(%.1f, %.1f)", text.left(), text.top(), text.right(), text.bottom());
    }
}
