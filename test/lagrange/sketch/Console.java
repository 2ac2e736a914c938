package lagrange.sketch;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.util.function.Supplier;

/**
 * What code prints while a test provokes a message (a broken file, a bad picture), captured
 * from System.out and System.err so that a passing test run prints nothing of the sketch's, and
 * so that the test can assert on it.
 */
public final class Console {

    /** What was printed, out and err together, and what the code returned. */
    public record Said<T>(T value, String printed) {
    }

    private Console() {
    }

    public static synchronized <T> Said<T> capture(Supplier<T> code) {
        PrintStream out = System.out;
        PrintStream err = System.err;
        ByteArrayOutputStream said = new ByteArrayOutputStream();
        PrintStream into = new PrintStream(said, true, StandardCharsets.UTF_8);
        try {
            System.setOut(into);
            System.setErr(into);
            T value = code.get();
            return new Said<>(value, said.toString(StandardCharsets.UTF_8));
        } finally {
            System.setOut(out);
            System.setErr(err);
        }
    }
}
