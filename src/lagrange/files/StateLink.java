package lagrange.files;

import java.io.ByteArrayOutputStream;
import java.nio.charset.StandardCharsets;
import java.util.Base64;
import java.util.Locale;
import java.util.zip.DataFormatException;
import java.util.zip.Deflater;
import java.util.zip.Inflater;

/**
 * A snapshot's JSON as the part of a link after '#' ({@code index.html#s1.eJyrVkrLz...}), and
 * back: the JSON without the spaces between its tokens, deflated with zlib's header and Adler-32
 * check, in URL-safe base64 without padding, after a version mark. So a link is a few hundred
 * characters, survives any mail or chat (letters, digits, '-', '_' and one '.'), and a damaged
 * or cut one is known as such by its check, not opened as some other state. What a link decodes
 * to is anyone's text: it is refused past the bounds a file has, and the caller reads it as it
 * reads a file (the bounded JSON reader, then the mode's own checks). Cost: O(length) both ways.
 */
public final class StateLink {

    /** What every link of this form starts with: a later form gets another mark, and these still open. */
    public static final String MARK = "s1.";

    private StateLink() {
    }

    /** The link's part after '#' for {@code json}, a snapshot as the sketch writes it. */
    public static String encode(String json) {
        byte[] text = compact(json).getBytes(StandardCharsets.UTF_8);
        Deflater deflater = new Deflater(Deflater.BEST_COMPRESSION);
        deflater.setInput(text);
        deflater.finish();
        ByteArrayOutputStream packed = new ByteArrayOutputStream(text.length / 2 + 16);
        byte[] chunk = new byte[4096];
        while (!deflater.finished()) {
            int made = deflater.deflate(chunk);
            packed.write(chunk, 0, made);
        }
        deflater.end();
        return MARK + Base64.getUrlEncoder().withoutPadding().encodeToString(packed.toByteArray());
    }

    /**
     * The JSON text a link's part after '#' holds (with or without the '#').
     *
     * @throws ReadProblem naming what is wrong: no state, another kind of link, a character no
     *     link holds (and where), a link cut short or damaged, a state larger than a file may be
     */
    public static String decode(String link) throws ReadProblem {
        String fragment = link.startsWith("#") ? link.substring(1) : link;
        if (fragment.isEmpty()) {
            throw new ReadProblem("", "holds no state: nothing follows the '#'");
        }
        if (!fragment.startsWith(MARK)) {
            throw new ReadProblem("", "is no state link of this sketch: it does not start with " + MARK);
        }
        String body = fragment.substring(MARK.length());
        for (int i = 0; i < body.length(); i++) {
            char c = body.charAt(i);
            if (!(c >= 'A' && c <= 'Z' || c >= 'a' && c <= 'z' || c >= '0' && c <= '9' || c == '-' || c == '_')) {
                throw new ReadProblem("", "has " + JsonText.shown(c) + " at character " + (MARK.length() + i + 1)
                        + ", which no state link holds (only letters, digits, - and _ follow " + MARK + ")");
            }
        }
        if (body.length() % 4 == 1) { // no base64 ends with one character of a group
            throw new ReadProblem("", "is cut short: copy the whole link");
        }
        return FileText.text(inflate(Base64.getUrlDecoder().decode(body)));
    }

    private static byte[] inflate(byte[] packed) throws ReadProblem {
        Inflater inflater = new Inflater();
        inflater.setInput(packed);
        ByteArrayOutputStream text = new ByteArrayOutputStream(packed.length * 4);
        byte[] chunk = new byte[4096];
        try {
            while (!inflater.finished()) {
                int made = inflater.inflate(chunk);
                // an empty state ends as it starts: finished, with nothing made
                if (made == 0 && !inflater.finished() && (inflater.needsInput() || inflater.needsDictionary())) {
                    throw new ReadProblem("", "is cut short: its state ends before it does; copy the whole link");
                }
                text.write(chunk, 0, made);
                if (text.size() > FileText.MAX_BYTES) {
                    throw new ReadProblem("", "is larger than " + String.format(Locale.ROOT, "%,d", FileText.MAX_BYTES)
                            + " bytes, the most a file may be");
                }
            }
            if (inflater.getRemaining() > 0) {
                throw new ReadProblem("", "is damaged: it goes on after its state ends");
            }
        } catch (DataFormatException damaged) {
            throw new ReadProblem("", "is damaged: its state does not decode (a character was changed, or it is cut short)");
        } finally {
            inflater.end();
        }
        return text.toByteArray();
    }

    /** The JSON without the white space between its tokens; strings as they are. O(length). */
    public static String compact(String json) {
        StringBuilder out = new StringBuilder(json.length());
        boolean inString = false;
        for (int i = 0; i < json.length(); i++) {
            char c = json.charAt(i);
            if (inString) {
                out.append(c);
                if (c == '\\' && i + 1 < json.length()) {
                    out.append(json.charAt(++i));
                } else if (c == '"') {
                    inString = false;
                }
            } else if (c == '"') {
                inString = true;
                out.append(c);
            } else if (c != ' ' && c != '\n' && c != '\r' && c != '\t') {
                out.append(c);
            }
        }
        return out.toString();
    }
}
