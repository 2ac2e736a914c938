package lagrange.draw;

/**
 * A text face the views draw in: a family every surface loads by the same name (DejaVu Sans and
 * DejaVu Sans Mono: the window's system fonts here, the page's bundled WOFF2 files), bold or not,
 * at a size in canvas units. So the text fits the same on every surface.
 *
 * @param family the font family's name, as CSS and Java's Font both take it
 * @param bold whether the bold weight
 * @param size the em size in canvas units, above 0
 */
public record Face(String family, boolean bold, float size) {

    public static final String SANS = "DejaVu Sans";
    public static final String MONO = "DejaVu Sans Mono";

    public Face {
        if (family == null || family.isBlank()) {
            throw new IllegalArgumentException("a face needs a family, not " + family);
        }
        if (!(size > 0) || Float.isInfinite(size)) {
            throw new IllegalArgumentException("a face's size must be above 0, not " + size);
        }
    }

    /** Processing's name for the size. */
    public float getSize() {
        return size;
    }

    /** The face as CSS names it: "bold 16px 'DejaVu Sans'" (sizes in the canvas's units). */
    public String css() {
        return (bold ? "bold " : "") + size + "px '" + family + "'";
    }
}
