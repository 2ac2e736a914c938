package lagrange.web;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.HashSet;
import java.util.List;
import java.util.Set;
import lagrange.view.Key;
import org.junit.jupiter.api.Test;

class TouchKeysTest {

    /** The keys the README gives each mode that no gesture does (a tap and a drag do the mouse's). */
    private static final List<Set<Key>> MODE_KEYS = List.of(
            Set.of(Key.typed('r'), Key.typed('i'), Key.typed(','), Key.typed('.'), Key.typed('v'), Key.typed('t'),
                    Key.typed('e'), Key.coded(Key.UP), Key.coded(Key.DOWN), Key.coded(Key.LEFT), Key.coded(Key.RIGHT)),
            Set.of(Key.typed('r'), Key.typed('R'), Key.typed('u'), Key.typed('j'), Key.typed('['), Key.typed(']'),
                    Key.typed('g'), Key.typed('c'), Key.typed(Key.BACKSPACE), Key.typed(' ')),
            Set.of(Key.typed(' '), Key.typed('g'), Key.typed('+'), Key.typed('-'), Key.typed('c'), Key.typed('a'),
                    Key.typed('A'), Key.typed('['), Key.typed(']'), Key.typed(Key.BACKSPACE), Key.coded(Key.LEFT),
                    Key.coded(Key.RIGHT)),
            Set.of(Key.typed('f'), Key.typed('c'), Key.typed(','), Key.typed('.'), Key.typed('r'), Key.typed('i')));

    @Test
    void everyModesKeysHaveAButtonAndNoButtonIsTwice() {
        for (int mode = 0; mode < MODE_KEYS.size(); mode++) {
            List<TouchKeys.Button> buttons = TouchKeys.of(mode, false);
            Set<Key> keys = new HashSet<>();
            Set<String> labels = new HashSet<>();
            for (TouchKeys.Button button : buttons) {
                assertTrue(keys.add(button.key()), "mode " + mode + ": one button a key, " + button);
                assertTrue(labels.add(button.label()), "mode " + mode + ": one label a button, " + button);
            }
            assertTrue(keys.containsAll(MODE_KEYS.get(mode)), "mode " + mode + " reaches its keys: " + keys);
            assertTrue(keys.containsAll(Set.of(Key.typed(Key.TAB), Key.typed('p'), Key.typed('o'), Key.typed('l'),
                    Key.typed('h'), Key.typed(TouchKeys.LINK))), "mode " + mode + " reaches the keys of every mode");
            assertEquals(Key.typed(Key.TAB), buttons.get(0).key(), "the mode's button first");
        }
    }

    @Test
    void inALessonItsKeysAreThere() {
        List<Key> keys = TouchKeys.of(0, true).stream().map(TouchKeys.Button::key).toList();
        assertTrue(keys.containsAll(List.of(Key.typed('n'), Key.typed('b'), Key.typed(Key.ENTER), Key.typed('l'))), keys.toString());
        assertTrue(TouchKeys.of(0, false).stream().noneMatch(b -> b.key().equals(Key.typed('n'))), "no page keys without a lesson");
    }
}
