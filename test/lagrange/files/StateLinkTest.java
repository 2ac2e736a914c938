package lagrange.files;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Base64;
import java.util.List;
import java.util.stream.Stream;
import java.util.zip.Deflater;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;

class StateLinkTest {

    /** Every shipped example and lesson page: what links are made of. */
    static List<Path> shipped() throws IOException {
        List<Path> files = new ArrayList<>();
        for (String folder : List.of("data/examples", "data/lesson")) {
            try (Stream<Path> inside = Files.list(Path.of(folder))) {
                inside.filter(f -> f.toString().endsWith(".json")).sorted().forEach(files::add);
            }
        }
        return files;
    }

    @ParameterizedTest
    @MethodSource("shipped")
    void everyShippedFileGoesThroughALinkAndBackAsItsCompactJson(Path file) throws IOException, ReadProblem {
        String json = Files.readString(file, StandardCharsets.UTF_8);
        String link = StateLink.encode(json);
        assertTrue(link.matches("s1\\.[A-Za-z0-9_-]+"), "URL-safe: " + link);
        assertEquals(StateLink.compact(json), StateLink.decode(link));
        assertEquals(StateLink.compact(json), StateLink.decode("#" + link), "with the '#' too");
        // compact: shorter than the file, and than its compact JSON written into a link as it is
        String plain = java.net.URLEncoder.encode(StateLink.compact(json), StandardCharsets.UTF_8);
        assertTrue(link.length() < json.length() && link.length() < plain.length(),
                link.length() + " characters for a file of " + json.length() + ", " + plain.length() + " URL-encoded");
    }

    @Test
    void compactDropsOnlyTheSpaceBetweenTokens() {
        assertEquals("{\"a\":\"x \\\" y\\\\\",\"b\":[1,2.5e3,true,null],\"c\":\"\\t two  spaces\"}",
                StateLink.compact("{ \"a\" : \"x \\\" y\\\\\",\n\t\"b\": [1, 2.5e3, true, null],\r\n \"c\": \"\\t two  spaces\" }"));
    }

    @Test
    void aLinkCutAnywhereIsRefusedNeverOpenedAsAnotherState() throws IOException, ReadProblem {
        String link = StateLink.encode(Files.readString(Path.of("data/examples/5-practice-4-cubic-subdivision.json")));
        for (int length = StateLink.MARK.length() + 1; length < link.length(); length++) {
            String cut = link.substring(0, length);
            ReadProblem refused = assertThrows(ReadProblem.class, () -> StateLink.decode(cut), "cut at " + length);
            assertTrue(refused.reason().startsWith("is cut short") || refused.reason().startsWith("is damaged"),
                    "cut at " + length + ": " + refused.reason());
        }
    }

    @Test
    void aChangedCharacterIsCaughtByTheCheck() throws IOException {
        String link = StateLink.encode(Files.readString(Path.of("data/examples/1-part-a-five-points.json")));
        int refused = 0;
        for (int at = StateLink.MARK.length(); at < link.length() - 1; at++) {
            char changed = link.charAt(at) == 'A' ? 'B' : 'A';
            String damaged = link.substring(0, at) + changed + link.substring(at + 1);
            try {
                StateLink.decode(damaged);
            } catch (ReadProblem problem) {
                refused++;
            }
        }
        // zlib's Adler-32 check (and the deflate stream's own structure) catch every change but
        // one that lands in the last group's unused bits, which the last character alone has
        assertEquals(link.length() - StateLink.MARK.length() - 1, refused, "every change refused");
    }

    @Test
    void refusalsSayWhatIsWrong() {
        assertEquals("holds no state: nothing follows the '#'", reason("#"));
        assertEquals("is no state link of this sketch: it does not start with s1.", reason("#mode=plot"));
        assertEquals("has '%' at character 6, which no state link holds (only letters, digits, - and _ follow s1.)",
                reason("s1.ab%41cd"));
        assertEquals("has '=' at character 8, which no state link holds (only letters, digits, - and _ follow s1.)",
                reason("s1.eJwD="));
        assertEquals("has U+00E9 at character 4, which no state link holds (only letters, digits, - and _ follow s1.)",
                reason("s1.\u00e9"));
        assertEquals("is cut short: copy the whole link", reason("s1.eJwDA"));
    }

    @Test
    void aLinkGoingOnAfterItsStateIsRefused() {
        String link = StateLink.encode("{\"format\": 1}");
        byte[] packed = Base64.getUrlDecoder().decode(link.substring(StateLink.MARK.length()));
        byte[] longer = java.util.Arrays.copyOf(packed, packed.length + 3);
        assertEquals("is damaged: it goes on after its state ends",
                reason(StateLink.MARK + Base64.getUrlEncoder().withoutPadding().encodeToString(longer)));
    }

    @Test
    void aStateLargerThanAFileMayBeIsRefusedAsItInflates() {
        // a million spaces inside a string deflate to a few kilobytes: the link's size says nothing
        String huge = "{\"title\": \"" + " ".repeat(FileText.MAX_BYTES) + "\"}";
        String link = StateLink.encode(huge);
        assertTrue(link.length() < 5_000, "a short link: " + link.length());
        assertEquals("is larger than 1,000,000 bytes, the most a file may be", reason(link));
    }

    @Test
    void whatALinkHoldsIsCheckedAsAFileIs() {
        String withControl = packed("{\"title\": \"a\u0001b\"}".getBytes(StandardCharsets.UTF_8));
        ReadProblem fromFile = assertThrows(ReadProblem.class,
                () -> FileText.text("{\"title\": \"a\u0001b\"}".getBytes(StandardCharsets.UTF_8)));
        assertEquals(fromFile.reason(), reason(withControl), "the file reader's own words");
        String notUtf8 = packed(new byte[] {'{', '"', (byte) 0xFF, '"', '}'});
        assertTrue(reason(notUtf8).contains("UTF-8"), reason(notUtf8));
    }

    /** A link of these exact bytes, made as encode makes one but without compacting them. */
    private static String packed(byte[] bytes) {
        Deflater deflater = new Deflater();
        deflater.setInput(bytes);
        deflater.finish();
        byte[] out = new byte[bytes.length + 64];
        int length = deflater.deflate(out);
        deflater.end();
        return StateLink.MARK + Base64.getUrlEncoder().withoutPadding().encodeToString(java.util.Arrays.copyOf(out, length));
    }

    private static String reason(String link) {
        return assertThrows(ReadProblem.class, () -> StateLink.decode(link), link).reason();
    }

    /** Found by StateLinkFuzzTest: an empty state came back "cut short", as its inflater ends at once. */
    @org.junit.jupiter.api.Test
    void anEmptyStateComesBackEmpty() throws ReadProblem {
        org.junit.jupiter.api.Assertions.assertEquals("", StateLink.decode(StateLink.encode("")));
        org.junit.jupiter.api.Assertions.assertEquals("", StateLink.decode(StateLink.encode(" \n ")));
    }
}
