package lagrange.mode;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

class PictureNumberingTest {

    @ParameterizedTest(name = "[{0}] -> {1}")
    @CsvSource(delimiter = ';', value = {
        "; 0",
        "readme-plot.png notes.txt; 0",
        "P000.jpg P000.json; 1",
        // a gap is not filled: numbers only grow, so no earlier snap is ever replaced
        "P000.jpg P007.jpg; 8",
        // a picture whose data was deleted, or data whose picture was, still holds its number
        "P003.json; 4",
        "P999.jpg; 1000",
        "P1234.jpg P12.jpg; 1235",
        // nine digits still count; ten would overflow an int and are passed over
        "P123456789.jpg; 123456790",
        "P1234567890.jpg P5.jpg; 6",
        "P01.png P002.jpeg xP009.jpg P009.jpg.bak; 0"
    })
    void nextIsOnePastTheHighestSnapshot(String names, int expected) {
        String[] files = names == null ? new String[0] : names.split(" ");
        assertEquals(expected, PictureNumbering.next(files));
    }

    @ParameterizedTest
    @CsvSource({"0, P000", "42, P042", "1234, P1234"})
    void baseNameHasAtLeastThreeDigits(int number, String expected) {
        assertEquals(expected, PictureNumbering.baseName(number));
    }

    @org.junit.jupiter.api.Test
    void aNegativeNumberIsRefused() {
        assertThrows(IllegalArgumentException.class, () -> PictureNumbering.baseName(-1));
    }
}
