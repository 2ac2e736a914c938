package lagrange.files;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** A file's text is checked before any parser sees it: size, encoding, and that it is text. */
class FileTextTest {

    @TempDir
    Path folder;

    private String refusal(byte[] bytes) throws IOException {
        Path file = Files.write(folder.resolve("f.json"), bytes);
        ReadProblem problem = assertThrows(ReadProblem.class, () -> FileText.read(file.toFile()));
        assertEquals("", problem.field(), "the file as a whole");
        return problem.getMessage();
    }

    @Test
    void aFileWithinTheBoundsIsReadAsUtf8Text() throws Exception {
        Path file = Files.writeString(folder.resolve("f.json"), "{\"name\": \"Zoë\"}\n\t\r", StandardCharsets.UTF_8);
        assertEquals("{\"name\": \"Zoë\"}\n\t\r", FileText.read(file.toFile()));
        byte[] most = new byte[FileText.MAX_BYTES];
        Arrays.fill(most, (byte) ' ');
        assertEquals(FileText.MAX_BYTES, FileText.read(Files.write(folder.resolve("g.json"), most).toFile()).length());
    }

    @Test
    void aUtf8ByteOrderMarkIsLeftOut() throws Exception {
        byte[] marked = {(byte) 0xEF, (byte) 0xBB, (byte) 0xBF, '{', '}'};
        assertEquals("{}", FileText.read(Files.write(folder.resolve("f.json"), marked).toFile()));
    }

    @Test
    void aFileLargerThanTheBoundIsRefusedBeforeItIsReadWhole() throws Exception {
        assertEquals("is larger than 1,000,000 bytes, the most a file may hold (1000001 bytes)",
                refusal(new byte[FileText.MAX_BYTES + 1]));
    }

    @Test
    void wideEncodingsAreNamed() throws Exception {
        assertEquals("is UTF-16 text: save it as UTF-8", refusal(new byte[] {(byte) 0xFF, (byte) 0xFE, '{', 0}));
        assertEquals("is UTF-16 text: save it as UTF-8", refusal(new byte[] {(byte) 0xFF, (byte) 0xFE}), "the mark alone");
        assertEquals("is UTF-16 text: save it as UTF-8", refusal(new byte[] {(byte) 0xFE, (byte) 0xFF, 0, '{'}));
        assertEquals("is UTF-32 text: save it as UTF-8", refusal(new byte[] {(byte) 0xFF, (byte) 0xFE, 0, 0, '{', 0, 0, 0}));
        assertEquals("is UTF-32 text: save it as UTF-8", refusal(new byte[] {0, 0, (byte) 0xFE, (byte) 0xFF, 0, 0, 0, '{'}));
    }

    @Test
    void bytesThatAreNotUtf8AreNamedWithTheirOffset() throws Exception {
        // Latin-1's e with diaeresis, as an old editor saves it
        assertEquals("is not UTF-8 text: byte 0xEB at offset 12 is no UTF-8 character",
                refusal("{\"name\": \"Zo\u00EB\"}".getBytes(StandardCharsets.ISO_8859_1)));
        assertEquals("is not UTF-8 text: byte 0x89 at offset 0 is no UTF-8 character",
                refusal(new byte[] {(byte) 0x89, 'P', 'N', 'G', '\r', '\n'}));
        // a UTF-8 sequence cut short at the end
        assertEquals("is not UTF-8 text: byte 0xC3 at offset 1 is no UTF-8 character", refusal(new byte[] {'{', (byte) 0xC3}));
    }

    @Test
    void controlCharactersAreNotText() throws Exception {
        assertEquals("is not text: it holds the control character U+0000 (character 1)", refusal(new byte[] {'{', 0, '}'}));
        assertEquals("is not text: it holds the control character U+007F (character 0)", refusal(new byte[] {0x7F}));
        assertEquals("is not text: it holds the control character U+001B (character 2)", refusal(new byte[] {'{', ' ', 0x1B}));
    }

    @Test
    void aMissingOrUnreadableFileIsSaid() throws Exception {
        assertEquals("does not exist", assertThrows(ReadProblem.class,
                () -> FileText.read(folder.resolve("none.json").toFile())).getMessage());
        Path dir = Files.createDirectories(folder.resolve("dir.json"));
        assertEquals("cannot be read", assertThrows(ReadProblem.class, () -> FileText.read(dir.toFile())).getMessage());
    }

    @Test
    void aShortFileIsNoWideText() throws Exception {
        assertEquals("is not text: it holds the control character U+0000 (character 0)", refusal(new byte[] {0}));
        assertEquals("is not UTF-8 text: byte 0xFF at offset 0 is no UTF-8 character", refusal(new byte[] {(byte) 0xFF}));
    }
}
