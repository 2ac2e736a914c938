package lagrange.fuzz;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.code_intelligence.jazzer.junit.FuzzTest;
import java.nio.charset.StandardCharsets;
import lagrange.files.Json;
import lagrange.files.ReadProblem;
import lagrange.files.StateLink;
import org.junit.jupiter.api.extension.ExtendWith;

/**
 * The state a link holds, anyone's text ({@code index.html#s1....}): any link is refused in the
 * words that say what is wrong with it (no state, another kind, a character no link holds, cut
 * short, damaged, too large, not text), or its state opens as a file does (the same checks as
 * {@link SnapshotFuzzTest}); and any text made into a link comes back out of it, compacted.
 */
@ExtendWith(QuietReplay.class)
class StateLinkFuzzTest {

    @FuzzTest
    void anyLink(byte[] bytes) throws Exception {
        String link = new String(bytes, StandardCharsets.UTF_8);
        String state;
        try {
            state = Budget.within("decoding the link", () -> StateLink.decode(link));
        } catch (ReadProblem refused) {
            String message = refused.getMessage();
            assertTrue(message.startsWith("holds no state") || message.startsWith("is no state link")
                    || message.contains("which no state link holds") || message.contains("cut short")
                    || message.contains("damaged") || message.startsWith("is larger than")
                    || Refusals.namesAPlaceOrABound(message), "a refusal that says nothing of the link: " + message);
            return;
        }
        Object tree;
        try {
            tree = Json.parse(state);
        } catch (ReadProblem notJson) {
            Refusals.namesWhere(notJson, null);
            return;
        }
        SnapshotFuzzTest.opens(tree);
    }

    @FuzzTest
    void anyStateComesBack(byte[] bytes) throws Exception {
        String json = new String(bytes, StandardCharsets.UTF_8);
        if (json.getBytes(StandardCharsets.UTF_8).length > 100_000) {
            return; // a link that long is no link anyone shares; the bound is the decoder's
        }
        String link = StateLink.encode(json);
        assertTrue(link.startsWith(StateLink.MARK), link);
        try {
            assertEquals(StateLink.compact(json), StateLink.decode("#" + link));
        } catch (ReadProblem refused) {
            // only what no file may hold is refused on the way back: it is not text
            assertTrue(Refusals.namesAPlaceOrABound(refused.getMessage()), refused.getMessage());
        }
    }
}
