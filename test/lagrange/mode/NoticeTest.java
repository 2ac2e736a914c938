package lagrange.mode;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.junit.jupiter.api.Test;

class NoticeTest {

    @Test
    void aNoticeShowsForItsDurationThenGoes() {
        Notice snapped = new Notice("snapped pictures/P000.jpg", 10_000);
        assertEquals("snapped pictures/P000.jpg", snapped.textAt(10_000), "from the moment it is shown");
        assertEquals("snapped pictures/P000.jpg", snapped.textAt(10_000 + Notice.DURATION_MILLIS - 1));
        assertEquals("", snapped.textAt(10_000 + Notice.DURATION_MILLIS), "gone after its duration");
        assertEquals("", snapped.textAt(9_999), "not before it was shown");
    }

    @Test
    void noNoticeSaysNothingAndTextIsRequired() {
        assertEquals("", Notice.NONE.textAt(0));
        assertThrows(NullPointerException.class, () -> new Notice(null, 0));
    }
}
