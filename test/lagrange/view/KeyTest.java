package lagrange.view;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

class KeyTest {

    @ParameterizedTest
    @CsvSource({
        // browser's name, Processing's key (as a number), its keyCode
        "a, 97, 65",
        "A, 65, 65",
        "',', 44, 44",
        "., 46, 46",
        "[, 91, 91",
        "0, 48, 48",
        "+, 43, 43",
        "Tab, 9, 9",
        "Enter, 10, 10",
        "Backspace, 8, 8",
        "Delete, 127, 127",
        "ArrowLeft, 65535, 37",
        "ArrowUp, 65535, 38",
        "ArrowRight, 65535, 39",
        "ArrowDown, 65535, 40",
        "PageUp, 65535, 33",
        "PageDown, 65535, 34",
    })
    void aBrowserKeyIsTheDesktopsKey(String name, int key, int keyCode) {
        assertEquals(new Key((char) key, keyCode), Key.fromBrowser(name, false));
    }

    @Test
    void spaceTypesASpace() {
        assertEquals(new Key(' ', 32), Key.fromBrowser(" ", false));
    }

    @Test
    void keysTheSketchHasNoUseForAreNone() {
        for (String name : new String[] {"Shift", "Control", "F5", "Escape", "Dead", "", null}) {
            assertNull(Key.fromBrowser(name, false), name);
        }
    }

    @Test
    void aKeyWithCtrlAltOrMetaStaysTheBrowsers() {
        assertNull(Key.fromBrowser("c", true), "Ctrl+C copies");
        assertNull(Key.fromBrowser("Tab", true));
    }

    @Test
    void typedAndCodedMakeTheSameKeys() {
        assertEquals(Key.fromBrowser("p", false), Key.typed('p'));
        assertEquals(Key.fromBrowser("ArrowUp", false), Key.coded(Key.UP));
    }
}
