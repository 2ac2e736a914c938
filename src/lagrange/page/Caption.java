package lagrange.page;

import java.math.BigDecimal;
import java.math.RoundingMode;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;

/**
 * What a snapshot shows, in words, from its JSON: the mode and what the mode was showing
 * ("function plot, 5 points, recursive, pyramid at t* = 300, level 2"), then the title of the
 * example it was opened from and the lesson page it was snapped on, when the file has them. A
 * field of an unexpected type is left out rather than guessed at: the caption never says more
 * than the file.
 */
final class Caption {

    private Caption() {
    }

    /**
     * The caption's lines, the mode's summary first.
     *
     * @param tree the snapshot's JSON as {@link JsonText} reads it
     */
    static List<String> of(Object tree) {
        List<String> lines = new ArrayList<>();
        if (!(tree instanceof Map<?, ?> file)) {
            lines.add("its JSON holds no object {...}, so what it shows is unknown");
            return lines;
        }
        lines.add(summary(file));
        if (file.get("title") instanceof String title && !title.isBlank()) {
            lines.add(title.strip());
        }
        if (file.get("lesson") instanceof Map<?, ?> lesson) {
            lines.add(lesson(lesson));
        }
        return lines;
    }

    private static String summary(Map<?, ?> file) {
        if (!(file.get("mode") instanceof String mode)) {
            return "a snapshot that names no mode";
        }
        List<String> parts = new ArrayList<>(List.of(mode));
        switch (mode) {
            case "function plot" -> plot(file, parts);
            case "curve by subdivision" -> curve(file, parts);
            case "animation" -> animation(file, parts);
            case "function samples" -> samples(file, parts);
            default -> { } // a mode this page does not know: its name says enough
        }
        return String.join(", ", parts);
    }

    private static void plot(Map<?, ?> file, List<String> parts) {
        int n = file.get("n") instanceof Double count ? count.intValue() : size(file.get("constraints"));
        addCount(parts, n, "point");
        addText(parts, file.get("method"), "");
        if (file.get("probe") instanceof Double probe) {
            parts.add("pyramid at t* = " + number(probe)
                    + (file.get("level") instanceof Double level ? ", level " + number(level) : ""));
        }
        addText(parts, file.get("explain"), "", "explaining: "); // the panel 'e' showed
    }

    private static void curve(Map<?, ?> file, List<String> parts) {
        addCount(parts, size(file.get("points")), "point");
        if (file.get("levels") instanceof Double levels) {
            parts.add("level " + number(levels));
        }
        addText(parts, file.get("parametrization"), " t-values");
        if (file.get("jSpline") instanceof Map<?, ?> jSpline && Boolean.TRUE.equals(jSpline.get("shown"))) {
            parts.add("with the J-spline" + (jSpline.get("s") instanceof Double s ? " (s = " + number(s) + ")" : ""));
        }
        if (Boolean.TRUE.equals(file.get("global"))) {
            parts.add("with the global polynomial");
        }
        if (Boolean.TRUE.equals(file.get("catmullRom"))) {
            parts.add("with the Catmull-Rom curve");
        }
    }

    private static void animation(Map<?, ?> file, List<String> parts) {
        addCount(parts, size(file.get("keyframes")), "keyframe");
        Object scheme = file.get("scheme");
        // the window's names of the schemes (lagrange.animation.KeyframeBlend.Scheme)
        addText(parts, "global".equals(scheme) ? "global polynomial"
                : "local".equals(scheme) ? "local cubic" : scheme, "");
        if (file.get("time") instanceof Double time) {
            parts.add("at t = " + number(time) + " s" + (Boolean.TRUE.equals(file.get("playing")) ? ", playing" : ""));
        }
    }

    /** The function-samples mode (another part of the sketch): its fields said as they are. */
    private static void samples(Map<?, ?> file, List<String> parts) {
        addText(parts, file.get("function"), "", "f = ");
        Object nodes = file.get("nodes");
        addCount(parts, size(nodes), "node");
        addText(parts, nodes, " nodes");
        if (file.get("n") instanceof Double n) {
            parts.add("n = " + number(n));
        }
        if (file.get("offsets") instanceof List<?> offsets) {
            long dragged = offsets.stream().filter(o -> o instanceof Double offset && offset != 0).count();
            if (dragged > 0) { // a sample dragged off f: the noise the picture shows on one datum
                parts.add(dragged + (dragged == 1 ? " sample" : " samples") + " dragged off f (noisy data)");
            }
        }
    }

    private static String lesson(Map<?, ?> lesson) {
        String page = lesson.get("page") instanceof Double number ? " " + number(number) : "";
        String of = !page.isEmpty() && lesson.get("pages") instanceof Double pages ? " of " + number(pages) : "";
        String caption = lesson.get("caption") instanceof String text && !text.isBlank() ? ": " + text.strip() : "";
        return "lesson page" + page + of + caption;
    }

    private static int size(Object list) {
        return list instanceof List<?> items ? items.size() : -1;
    }

    private static void addCount(List<String> parts, int count, String thing) {
        if (count >= 0) {
            parts.add(count + " " + thing + (count == 1 ? "" : "s"));
        }
    }

    private static void addText(List<String> parts, Object value, String suffix) {
        addText(parts, value, suffix, "");
    }

    private static void addText(List<String> parts, Object value, String suffix, String prefix) {
        if (value instanceof String text && !text.isBlank()) {
            parts.add(prefix + text.strip() + suffix);
        }
    }

    /** A number as a person writes it: 300, 0.5, 1.25 (at most three decimals), never 300.0. */
    static String number(double value) {
        return BigDecimal.valueOf(value).setScale(3, RoundingMode.HALF_EVEN).stripTrailingZeros().toPlainString();
    }
}
