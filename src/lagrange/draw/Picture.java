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

    /**
     * The picture in a file's bytes, its size read from the header (PNG's IHDR, GIF's screen,
     * JPEG's frame header), without decoding it; null for bytes of no such picture.
     */
    public static Picture of(byte[] file) {
        if (file == null) {
            return null;
        }
        if (file.length >= 24 && (file[0] & 0xFF) == 0x89 && file[1] == 'P' && file[2] == 'N' && file[3] == 'G') {
            return sized(file, "image/png", bigEndian(file, 16, 4), bigEndian(file, 20, 4));
        }
        if (file.length >= 10 && file[0] == 'G' && file[1] == 'I' && file[2] == 'F') {
            return sized(file, "image/gif", (file[6] & 0xFF) | (file[7] & 0xFF) << 8, (file[8] & 0xFF) | (file[9] & 0xFF) << 8);
        }
        if (file.length >= 4 && (file[0] & 0xFF) == 0xFF && (file[1] & 0xFF) == 0xD8) {
            return jpeg(file);
        }
        return null;
    }

    /** A JPEG's size, from its first start-of-frame marker (SOF0 to SOF15 but DHT, JPG and DAC). */
    private static Picture jpeg(byte[] file) {
        int at = 2;
        while (at + 9 < file.length && (file[at] & 0xFF) == 0xFF) {
            int marker = file[at + 1] & 0xFF;
            int length = bigEndian(file, at + 2, 2);
            if (marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC) {
                return sized(file, "image/jpeg", bigEndian(file, at + 7, 2), bigEndian(file, at + 5, 2));
            }
            at += 2 + length;
        }
        return null;
    }

    private static Picture sized(byte[] file, String mediaType, int width, int height) {
        return width >= 1 && height >= 1 ? new Picture(file, mediaType, width, height) : null;
    }

    private static int bigEndian(byte[] bytes, int at, int count) {
        int value = 0;
        for (int k = 0; k < count; k++) {
            value = value << 8 | bytes[at + k] & 0xFF;
        }
        return value;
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
