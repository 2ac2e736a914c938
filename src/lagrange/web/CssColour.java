package lagrange.web;

import java.util.HashMap;
import java.util.Map;
import lagrange.draw.Canvas;

/**
 * A colour as Processing reads an int ({@link Canvas#argb}), written as the CSS text the HTML
 * canvas takes: "#rrggbb" when opaque, else "rgba(r,g,b,a)". Kept once made, since a frame sets
 * the same few colours hundreds of times and the context parses the text on every change.
 */
final class CssColour {

    /** More colours than any frame uses (the fades of a drag make a few dozen): then it starts over. */
    private static final int MOST_KEPT = 4096;
    private static final Map<Integer, String> MADE = new HashMap<>();

    private CssColour() {
    }

    static String of(int colour) {
        int argb = Canvas.argb(colour);
        String made = MADE.get(argb);
        if (made == null) {
            if (MADE.size() >= MOST_KEPT) {
                MADE.clear();
            }
            made = write(argb);
            MADE.put(argb, made);
        }
        return made;
    }

    /** The alpha channel of {@code colour} as Processing reads it, 0 (clear) to 255. */
    static int alpha(int colour) {
        return Canvas.argb(colour) >>> 24;
    }

    static String write(int argb) {
        int alpha = argb >>> 24;
        int red = argb >> 16 & 0xFF;
        int green = argb >> 8 & 0xFF;
        int blue = argb & 0xFF;
        if (alpha == 0xFF) {
            String hex = Integer.toHexString(0x1000000 | argb & 0xFFFFFF);
            return "#" + hex.substring(1);
        }
        // the canvas rounds alpha to 1/255 steps: three decimals tell every step apart
        return "rgba(" + red + "," + green + "," + blue + "," + alphaText(alpha) + ")";
    }

    /** alpha / 255 with three decimals, exact and the same on every surface (no String.format). */
    private static String alphaText(int alpha) {
        int thousandths = (alpha * 1000 + 127) / 255;
        return thousandths / 1000 + "." + String.valueOf(1000 + thousandths % 1000).substring(1);
    }
}
