package lagrange.files;

import java.io.File;
import java.io.IOException;
import java.io.InputStream;
import java.nio.ByteBuffer;
import java.nio.CharBuffer;
import java.nio.charset.CharsetDecoder;
import java.nio.charset.CoderResult;
import java.nio.charset.CodingErrorAction;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.util.Locale;

/**
 * The text of a file the sketch reads (a snapshot, an example, author.json), checked before any
 * parser sees it: at most {@link #MAX_BYTES} bytes, UTF-8, and text (no control character but
 * tab and line breaks). Each refusal says which rule the file broke and where, so that a file
 * made to hurt (megabytes, UTF-16, a picture renamed .json) costs a message, not the window.
 */
public final class FileText {

    /** A snapshot is a few kilobytes; this leaves room for any hand-made file, and no more. */
    public static final int MAX_BYTES = 1_000_000;

    private static final byte[] UTF8_MARK = {(byte) 0xEF, (byte) 0xBB, (byte) 0xBF};

    private FileText() {
    }

    /**
     * The file's text, without a UTF-8 byte order mark if it starts with one.
     *
     * @throws ReadProblem (field "") if the file is missing, unreadable, larger than
     *     {@link #MAX_BYTES}, UTF-16 or UTF-32, not UTF-8, or holds a control character
     */
    public static String read(File file) throws ReadProblem {
        if (!file.exists()) {
            throw new ReadProblem("", "does not exist");
        }
        byte[] bytes;
        try (InputStream in = Files.newInputStream(file.toPath())) {
            // one byte past the bound tells that the file is larger, without reading it all
            bytes = in.readNBytes(MAX_BYTES + 1);
        } catch (IOException | RuntimeException unreadable) {
            throw new ReadProblem("", "cannot be read");
        }
        if (bytes.length > MAX_BYTES) {
            throw new ReadProblem("", "is larger than " + String.format(Locale.ROOT, "%,d", MAX_BYTES)
                    + " bytes, the most a file may hold (" + file.length() + " bytes)");
        }
        return text(bytes);
    }

    /** The bytes as text, by the rules of {@link #read}. */
    static String text(byte[] bytes) throws ReadProblem {
        String wide = wideEncoding(bytes);
        if (!wide.isEmpty()) {
            throw new ReadProblem("", "is " + wide + " text: save it as UTF-8");
        }
        int start = startsWith(bytes, UTF8_MARK) ? UTF8_MARK.length : 0;
        CharsetDecoder decoder = StandardCharsets.UTF_8.newDecoder()
                .onMalformedInput(CodingErrorAction.REPORT).onUnmappableCharacter(CodingErrorAction.REPORT);
        ByteBuffer in = ByteBuffer.wrap(bytes, start, bytes.length - start);
        CharBuffer out = CharBuffer.allocate(bytes.length);
        CoderResult result = decoder.decode(in, out, true);
        if (result.isError()) {
            throw new ReadProblem("", "is not UTF-8 text: byte " + hex(bytes[in.position()]) + " at offset "
                    + in.position() + " is no UTF-8 character");
        }
        decoder.flush(out);
        String text = out.flip().toString();
        for (int i = 0; i < text.length(); i++) {
            char c = text.charAt(i);
            if (Character.isISOControl(c) && c != '\t' && c != '\n' && c != '\r') {
                throw new ReadProblem("", "is not text: it holds the control character U+"
                        + String.format(Locale.ROOT, "%04X", (int) c) + " (character " + i + ")");
            }
        }
        return text;
    }

    /** "UTF-16" or "UTF-32" when the bytes start with that encoding's mark, else "". */
    private static String wideEncoding(byte[] bytes) {
        if (startsWith(bytes, new byte[] {(byte) 0xFF, (byte) 0xFE, 0, 0})
                || startsWith(bytes, new byte[] {0, 0, (byte) 0xFE, (byte) 0xFF})) {
            return "UTF-32";
        }
        if (startsWith(bytes, new byte[] {(byte) 0xFF, (byte) 0xFE})
                || startsWith(bytes, new byte[] {(byte) 0xFE, (byte) 0xFF})) {
            return "UTF-16";
        }
        return "";
    }

    private static boolean startsWith(byte[] bytes, byte[] prefix) {
        if (bytes.length < prefix.length) {
            return false;
        }
        for (int i = 0; i < prefix.length; i++) {
            if (bytes[i] != prefix[i]) {
                return false;
            }
        }
        return true;
    }

    private static String hex(byte b) {
        return String.format(Locale.ROOT, "0x%02X", b & 0xFF);
    }
}
