package lagrange.fuzz;

import com.code_intelligence.jazzer.utils.Log;
import java.io.OutputStream;
import java.io.PrintStream;
import org.junit.jupiter.api.extension.BeforeAllCallback;
import org.junit.jupiter.api.extension.ExtensionContext;

/**
 * Keeps Jazzer's notes off the console when a fuzz target only replays its corpus (the normal
 * test run, where a passing run prints nothing but Maven's own lines); when it fuzzes
 * (JAZZER_FUZZ=1), its progress and findings are the point, and print as Jazzer prints them. A
 * finding in a replay still fails the test with its exception, which Surefire prints.
 */
public final class QuietReplay implements BeforeAllCallback {

    @Override
    public void beforeAll(ExtensionContext context) {
        if (!fuzzing()) {
            // before Jazzer's arguments provider installs its agent, which notes every hook it loads
            Log.fixOutErr(System.out, new PrintStream(OutputStream.nullOutputStream()));
        }
    }

    /** Whether this run fuzzes, as Jazzer decides it: JAZZER_FUZZ set to a true value. */
    static boolean fuzzing() {
        String fuzz = System.getenv("JAZZER_FUZZ");
        return fuzz != null && !fuzz.isEmpty() && !fuzz.equals("0") && !fuzz.equalsIgnoreCase("false");
    }
}
