package lagrange.draw;

/**
 * A picture as its file holds it (JPEG, PNG or GIF bytes) and its size in pixels, which every
 * surface decodes its own way (Processing's image, the browser's, an SVG's embedded data URL).
 * The bytes are never changed: the picture keeps its own copy.
 */
public final class Picture {

    private final byte[] encoded;
    private final String mediaType;
    private final int width;
    private final int height;

    /**
     * @param encoded the file's bytes
     * @param mediaType "image/jpeg", "image/png" or "image/gif"
     * @throws IllegalArgumentException for no bytes or a size below 1 x 1
     */
    public Picture(byte[] encoded, String mediaType, int width, int height) {
        if (encoded == null || encoded.length == 0) {
            throw new IllegalArgumentException("a picture needs its file's bytes");
        }
        if (width < 1 || height < 1) {
            throw new IllegalArgumentException("a picture is at least 1 x 1 pixels, not " + width + " x " + height);
        }
        this.encoded = encoded.clone();
        this.mediaType = mediaType;
        this.width = width;
        this.height = height;
    }

    /** The file's bytes, a copy. */
    public byte[] encoded() {
        return encoded.clone();
    }

    public String mediaType() {
        return mediaType;
    }

    public int width() {
        return width;
    }

    public int height() {
        return height;
    }

    /** The picture as a data URL, for an SVG's or a page's image. */
    public String dataUrl() {
        return "data:" + mediaType + ";base64," + java.util.Base64.getEncoder().encodeToString(encoded);
    }
}
