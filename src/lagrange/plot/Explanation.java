package lagrange.plot;

import java.util.Arrays;
import java.util.List;
import java.util.Locale;

/**
 * The lesson's explanations of the function plot, one slide of the lecture each, cycled by 'e':
 * off, the key idea for n = 3, uniqueness, the recursive implementation, the iterative one, off.
 */
public enum Explanation {
    OFF,
    /** G(t), B(t) and R(t) = G(t) + f(t) (B(t) - G(t)) through three points. */
    KEY_IDEA,
    /** The recursive and iterative forms and the weighted sum agree at every sample; the weights sum to 1. */
    UNIQUENESS,
    /** The lecture's f(i,t,j) and its 2^n - 1 calls at t*. */
    RECURSIVE,
    /** The lecture's one-array update and the array F after each round at t*. */
    ITERATIVE;

    /** The names a snapshot writes, every one but OFF's (off is no field at all). */
    public static final List<String> LABELS =
            Arrays.stream(values()).filter(e -> e != OFF).map(Explanation::label).toList();

    /** The name a snapshot's "explain" writes: "key idea", "uniqueness", "recursive", "iterative"; "off". */
    public String label() {
        return name().toLowerCase(Locale.ROOT).replace('_', ' ');
    }

    /** The one a label names, as {@link #label()} writes it. */
    public static Explanation of(String label) {
        for (Explanation explanation : values()) {
            if (explanation.label().equals(label)) {
                return explanation;
            }
        }
        throw new IllegalArgumentException("explain is \"" + label + "\": it must be one of " + LABELS);
    }

    /** The next in the cycle of 'e', off after the last. */
    Explanation next() {
        return values()[(ordinal() + 1) % values().length];
    }
}
