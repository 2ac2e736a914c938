package lagrange.window;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Optional;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

class ArgumentsTest {

    @Test
    void noArgumentsGiveTheDefaultWindowAndNothingToOpen() {
        Arguments none = Arguments.parse(List.of());
        assertEquals(600, none.width());
        assertEquals(600, none.height());
        assertFalse(none.present());
        assertEquals(0, none.display());
        assertEquals(Optional.empty(), none.lesson());
        assertFalse(none.page());
        assertEquals(Optional.empty(), none.file());
    }

    @Test
    void everyOptionAndAFileInAnyOrder() {
        Arguments asked = Arguments.parse(List.of("--lesson=my lesson", "pictures/P003.json", "--size=1280x720", "--page"));
        assertEquals(1280, asked.width());
        assertEquals(720, asked.height());
        assertEquals(Optional.of("my lesson"), asked.lesson());
        assertTrue(asked.page());
        assertEquals(Optional.of("pictures/P003.json"), asked.file());
        Arguments present = Arguments.parse(List.of("--present", "--display=2", "--lesson"));
        assertTrue(present.present());
        assertEquals(2, present.display());
        assertEquals(Optional.of(Arguments.LECTURE_LESSON), present.lesson());
    }

    @Test
    void theSmallestAndLargestSizesAreTaken() {
        assertEquals(200, Arguments.parse(List.of("--size=200x10000")).width());
        assertEquals(10000, Arguments.parse(List.of("--size=200x10000")).height());
        assertEquals(64, Arguments.parse(List.of("--display=64")).display());
        assertEquals(1, Arguments.parse(List.of("--display=1")).display());
    }

    @ParameterizedTest
    @ValueSource(strings = {"--size=1280", "--size=1280x", "--size=x720", "--size=1280x720x2", "--size=199x600",
        "--size=600x10001", "--size=12.5x600", "--display=0", "--display=65", "--display=one", "--sizes=1x1",
        "--lessons", "--lesson="})
    void aSlipIsRefusedByName(String argument) {
        IllegalArgumentException refused = assertThrows(IllegalArgumentException.class,
                () -> Arguments.parse(List.of(argument, "file.json")));
        assertTrue(refused.getMessage().startsWith(argument) || refused.getMessage().startsWith("unknown option "
                + argument), refused.getMessage());
    }

    @Test
    void twoFilesOrASizeWithPresentAreRefused() {
        assertTrue(assertThrows(IllegalArgumentException.class, () -> Arguments.parse(List.of("a.json", "b.json")))
                .getMessage().contains("a.json and b.json"));
        assertTrue(assertThrows(IllegalArgumentException.class,
                () -> Arguments.parse(List.of("--size=800x600", "--present"))).getMessage().contains("--present"));
    }

    @Test
    void anEmptyArgumentIsRefusedAsOne() {
        // ArgumentsFuzzTestInputs/commandLine/empty-arguments-as-two-files: "one file at a time:  and "
        assertEquals(Arguments.EMPTY, assertThrows(IllegalArgumentException.class,
                () -> Arguments.parse(List.of("", ""))).getMessage());
        assertEquals(Arguments.EMPTY, assertThrows(IllegalArgumentException.class,
                () -> Arguments.parse(List.of("--page", ""))).getMessage());
        assertTrue(Arguments.EMPTY.startsWith("an empty argument (\"\")"));
    }

    @Test
    void theMessagesSayWhatIsWrong() {
        assertEquals("--size=12.5x600: \"12.5\" is not a whole number",
                assertThrows(IllegalArgumentException.class, () -> Arguments.parse(List.of("--size=12.5x600"))).getMessage());
        assertEquals("--size=199x600: 199 is not from 200 to 10000",
                assertThrows(IllegalArgumentException.class, () -> Arguments.parse(List.of("--size=199x600"))).getMessage());
        assertEquals("--display=0: 0 is not from 1 to 64",
                assertThrows(IllegalArgumentException.class, () -> Arguments.parse(List.of("--display=0"))).getMessage());
    }
}
