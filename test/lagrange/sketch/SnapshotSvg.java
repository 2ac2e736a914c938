package lagrange.sketch;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import lagrange.draw.Canvas;
import lagrange.draw.Face;
import lagrange.view.DrawnScene;
import lagrange.window.Layout;
import processing.data.JSONObject;

/**
 * A snapshot's SVG (the frame the window showed when 'p' was pressed) read back as the offscreen
 * tests see a frame: each text as a box in window pixels with its size and the clip it was drawn
 * in, each disk as its box and fill. The SVG gives a text's anchor, baseline and size; its box is
 * measured as the window measured it, in the same face at the scale it was drawn at (the stage's,
 * or the column's for a text clipped to the column), so a box rests on a clip's edge to the
 * pixel as it did in the window. SvgCanvas writes one element a line, a clip as a group.
 */
final class SnapshotSvg {

    /** A disk as drawn, with its fill colour (RGB). */
    record Disk(DrawnScene.Disk box, int fill) {
    }

    private static final Pattern TEXT = Pattern.compile("<text x=\"([-\\d.]+)\" y=\"([-\\d.]+)\" font-family=\"([^,\"]+)"
            + "[^\"]*\" font-size=\"([\\d.]+)\"( font-weight=\"bold\")? text-anchor=\"(\\w+)\"[^>]*>(.*)</text>");
    private static final Pattern ELLIPSE = Pattern.compile("<ellipse cx=\"([-\\d.]+)\" cy=\"([-\\d.]+)\" rx=\"([\\d.]+)\""
            + " ry=\"([\\d.]+)\" fill=\"#([0-9a-f]{6})\"");
    private static final Pattern CLIP = Pattern.compile("<clipPath id=\"\\w+\"><rect x=\"([-\\d.]+)\" y=\"([-\\d.]+)\""
            + " width=\"([\\d.]+)\" height=\"([\\d.]+)\"/>");

    final List<DrawnScene.Text> texts = new ArrayList<>();
    final List<Disk> disks = new ArrayList<>();
    final int width;
    final int height;

    /** The SVG of snapshot {@code svg}, laid out as its JSON's "view" says. */
    SnapshotSvg(Path svg, JSONObject data) throws IOException {
        String file = Files.readString(svg, StandardCharsets.UTF_8);
        Matcher size = Pattern.compile("<svg [^>]*width=\"(\\d+)\" height=\"(\\d+)\"").matcher(file);
        if (!size.find()) {
            throw new AssertionError(svg + " names no size");
        }
        width = Integer.parseInt(size.group(1));
        height = Integer.parseInt(size.group(2));
        JSONObject view = data.getJSONObject("view");
        float stageScale = (float) view.getDouble("scale");
        boolean wide = Layout.isWide(width, height);
        float columnScale = wide ? stageScale : Math.min(width, height) / (float) Layout.STAGE;
        // where the column begins: beside the stage in a wide window, below it in a square one
        float columnStart = (float) ((wide ? view.getDouble("x") : view.getDouble("y")) + Layout.STAGE * stageScale);
        Canvas metrics = new DrawnScene(width, height);
        float[] whole = {0, 0, width, height};
        float[] clip = whole;
        for (String line : file.split("\n")) {
            Matcher text = TEXT.matcher(line);
            Matcher ellipse = ELLIPSE.matcher(line);
            Matcher clipRect = CLIP.matcher(line);
            if (clipRect.find()) {
                float x = f(clipRect, 1);
                float y = f(clipRect, 2);
                clip = new float[] {x, y, x + f(clipRect, 3), y + f(clipRect, 4)};
            } else if (line.equals("</g>")) {
                clip = whole;
            } else if (text.find()) {
                boolean inColumn = (wide ? clip[0] : clip[1]) >= columnStart - 0.01f;
                float scale = inColumn ? columnScale : stageScale;
                texts.add(measured(metrics, text, scale, clip));
            } else if (ellipse.find()) {
                float cx = f(ellipse, 1);
                float cy = f(ellipse, 2);
                float rx = f(ellipse, 3);
                float ry = f(ellipse, 4);
                disks.add(new Disk(new DrawnScene.Disk(cx - rx, cy - ry, cx + rx, cy + ry),
                        Integer.parseInt(ellipse.group(5), 16)));
            }
        }
    }

    /** The text's box, measured in its face at its size in units, then scaled as the window drew it. */
    private static DrawnScene.Text measured(Canvas metrics, Matcher text, float scale, float[] clip) {
        float pixels = f(text, 4);
        String words = text.group(7).replace("&lt;", "<").replace("&gt;", ">").replace("&amp;", "&");
        metrics.textFont(new Face(text.group(3), text.group(5) != null, pixels / scale));
        float width = metrics.textWidth(words) * scale;
        float x = f(text, 1);
        float baseline = f(text, 2);
        String anchor = text.group(6);
        float left = anchor.equals("middle") ? x - width / 2 : anchor.equals("end") ? x - width : x;
        return new DrawnScene.Text(words, left, baseline - metrics.textAscent() * scale, left + width,
                baseline + metrics.textDescent() * scale, pixels, clip);
    }

    private static float f(Matcher matcher, int group) {
        return Float.parseFloat(matcher.group(group));
    }

    /** The disks' boxes alone, as the rules take them. */
    List<DrawnScene.Disk> diskBoxes() {
        return disks.stream().map(Disk::box).toList();
    }

    /** The texts shown whole or in part, joined by spaces: what a reader of the frame can read. */
    String shownText() {
        return String.join(" ", texts.stream().filter(lagrange.view.TextRules::isShown).map(DrawnScene.Text::text).toList());
    }
}
