package lagrange.fuzz;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.code_intelligence.jazzer.junit.FuzzTest;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import lagrange.window.Arguments;
import org.junit.jupiter.api.extension.ExtendWith;

/**
 * The command line after the sketch's class name, for any arguments: the bytes split at NUL,
 * which no argument of a real command line can hold. Either the arguments are refused, with a
 * message that names one of them (or the two options that clash), or they open to what they
 * ask for, within its bounds, and the command line written back from it asks for the same.
 */
@ExtendWith(QuietReplay.class)
class ArgumentsFuzzTest {

    @FuzzTest
    void commandLine(byte[] bytes) throws Exception {
        List<String> arguments = Arrays.asList(new String(bytes, StandardCharsets.UTF_8).split("\0", -1));
        Arguments asked;
        try {
            asked = Budget.within("the command line", () -> Arguments.parse(arguments));
        } catch (IllegalArgumentException refused) {
            String message = refused.getMessage();
            assertTrue(arguments.stream().anyMatch(argument -> !argument.isEmpty() && message.contains(argument))
                    || message.contains("--size") && message.contains("--present")
                    || arguments.contains("") && message.contains("\"\""),
                    "a refusal that names no argument: " + message + " for " + arguments);
            return;
        }
        assertTrue(asked.width() >= Arguments.SMALLEST && asked.width() <= Arguments.LARGEST, asked.toString());
        assertTrue(asked.height() >= Arguments.SMALLEST && asked.height() <= Arguments.LARGEST, asked.toString());
        assertFalse(asked.present() && (asked.width() != Arguments.DEFAULT_SIZE
                || asked.height() != Arguments.DEFAULT_SIZE), asked.toString());
        asked.file().ifPresent(file -> assertFalse(file.startsWith("--"), asked.toString()));
        assertEquals(asked, Arguments.parse(written(asked)), "written back as " + written(asked));
    }

    /** The command line that asks for {@code asked}, option by option. */
    static List<String> written(Arguments asked) {
        List<String> line = new ArrayList<>();
        if (asked.width() != Arguments.DEFAULT_SIZE || asked.height() != Arguments.DEFAULT_SIZE) {
            line.add("--size=" + asked.width() + "x" + asked.height());
        }
        if (asked.present()) {
            line.add("--present");
        }
        if (asked.display() != 0) {
            line.add("--display=" + asked.display());
        }
        asked.lesson().ifPresent(lesson -> line.add("--lesson=" + lesson));
        if (asked.page()) {
            line.add("--page");
        }
        asked.file().ifPresent(line::add);
        return line;
    }
}
