package lagrange.draw;

import java.util.Locale;

/** How {@link SvgCanvas} writes its numbers, colours and texts into SVG's attributes and elements. */
final class SvgText {

    private SvgText() {
    }

    /** A coordinate to a hundredth of a unit, without trailing ".00". */
    static String n(float value) {
        String text = String.format(Locale.ROOT, "%.2f", value);
        return text.endsWith(".00") ? text.substring(0, text.length() - 3) : text;
    }

    static String colour(int colour) {
        return String.format(Locale.ROOT, "#%06x", Canvas.argb(colour) & 0xFFFFFF);
    }

    static String paint(String what, Integer colour) {
        if (colour == null) {
            return " " + what + "=\"none\"";
        }
        int alpha = Canvas.argb(colour) >>> 24;
        return " " + what + "=\"" + colour(colour) + "\"" + (alpha == 255 ? "" : " " + what + "-opacity=\"" + n(alpha / 255f) + "\"");
    }

    /** The text as XML character data: the three characters that would end it, escaped. */
    static String escape(String text) {
        return text.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;");
    }

}
