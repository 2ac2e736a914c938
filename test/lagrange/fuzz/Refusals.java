package lagrange.fuzz;

import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.util.List;
import java.util.Map;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import lagrange.files.ReadProblem;

/**
 * What a refusal must say: where the file is wrong. A problem of the whole file names the
 * character, the byte or the bound it broke; a problem of a field names a field the file has
 * (a missing one inside an object it has); a mode's refusal of a state starts with the field
 * whose value it cannot show.
 */
final class Refusals {

    /** How a problem of the whole file says where, or which bound. */
    private static final Pattern WHOLE_FILE = Pattern.compile(".*(character \\d+|byte 0x[0-9A-F]{2} at offset \\d+"
            + "|U\\+[0-9A-F]{4}|(deeper|longer|larger|more) than [\\d,]+|UTF-(16|32)|is not a JSON object \\{\\.\\.\\.\\}"
            + "|does not exist|cannot be read).*", Pattern.DOTALL);
    /** One step of a field's path: a name, then any indexes, as {@code constraints[2]}. */
    private static final Pattern STEP = Pattern.compile("([A-Za-z]+)((?:\\[\\d+\\])*)");
    private static final Pattern INDEX = Pattern.compile("\\[(\\d+)\\]");

    private Refusals() {
    }

    /**
     * Fails unless the problem names where: {@code tree} is the file's JSON tree, null when the
     * text was no JSON.
     */
    static void namesWhere(ReadProblem problem, Object tree) {
        if (problem.field().isEmpty()) {
            assertTrue(namesAPlaceOrABound(problem.getMessage()), "a problem that names no place: " + problem);
            return;
        }
        Object at = tree;
        String[] steps = problem.field().split("\\.", -1);
        for (int s = 0; s < steps.length; s++) {
            Matcher step = STEP.matcher(steps[s]);
            assertTrue(step.matches(), "a field that is no path: " + problem.field());
            boolean last = s == steps.length - 1;
            if (!(at instanceof Map<?, ?> object) || !object.containsKey(step.group(1))) {
                assertTrue(last && at instanceof Map<?, ?> && problem.reason().startsWith("is missing"),
                        "a field the file does not have: " + problem.getMessage());
                return;
            }
            at = object.get(step.group(1));
            Matcher index = INDEX.matcher(step.group(2));
            while (index.find()) {
                int i = Integer.parseInt(index.group(1));
                if (!(at instanceof List<?> items) || i >= items.size()) {
                    fail("an item the file does not have: " + problem.getMessage());
                    return;
                }
                at = items.get(i);
            }
        }
    }

    /** Whether a problem of a whole file says where, or which bound or encoding it broke. */
    static boolean namesAPlaceOrABound(String message) {
        return WHOLE_FILE.matcher(message).matches();
    }

    /** Fails unless the mode's refusal starts with the name of a field of the file. */
    static void namesAField(String refusal, Object tree) {
        Matcher field = Pattern.compile("([A-Za-z]+).*", Pattern.DOTALL).matcher(refusal);
        assertTrue(field.matches() && tree instanceof Map<?, ?> file && file.containsKey(field.group(1)),
                "a refusal that names no field of the file: " + refusal);
    }
}
