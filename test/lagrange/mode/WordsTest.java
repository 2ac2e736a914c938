package lagrange.mode;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

class WordsTest {

    @ParameterizedTest
    @CsvSource({
        "0, 0 points",
        "1, 1 point",
        "2, 2 points",
        "11, 11 points",
    })
    void onlyOneIsSingular(int count, String words) {
        assertEquals(words, Words.count(count, "point"));
    }
}
