package lagrange.files;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.Optional;
import lagrange.Neville.Method;
import lagrange.plot.Explanation;
import lagrange.plot.PlotState;

/**
 * A function plot's fields: {@code constraints} [{t, y}, ...], {@code n}, {@code selected}
 * (absent, null or -1 for none), {@code method}, and the pyramid view's {@code probe} and
 * {@code level}, both or neither, and the explanation {@code explain} ("key idea", "uniqueness",
 * "recursive" or "iterative"; absent when off). The pyramid's {@code tableau} and {@code weights} follow from
 * the rest and are not read.
 */
final class PlotReader {

    private static final List<String> METHODS = Arrays.stream(Method.values()).map(Method::label).toList();

    private PlotReader() {
    }

    static PlotState read(Fields file) throws ReadProblem {
        List<PlotState.Constraint> constraints = new ArrayList<>();
        for (Fields c : file.objects("constraints")) {
            constraints.add(new PlotState.Constraint(c.number("t"), c.number("y")));
        }
        int n = file.integer("n");
        int selected = file.indexOrNone("selected");
        Method method = Method.valueOf(file.choice("method", METHODS).toUpperCase(Locale.ROOT));
        Explanation explain = file.has("explain") ? Explanation.of(file.choice("explain", Explanation.LABELS))
                : Explanation.OFF;
        return new PlotState(constraints, n, selected, method, pyramid(file), explain);
    }

    private static Optional<PlotState.Pyramid> pyramid(Fields file) throws ReadProblem {
        if (file.has("probe") != file.has("level")) {
            String missing = file.has("probe") ? "level" : "probe";
            throw file.problem(missing, "is missing: the pyramid view needs both probe and level");
        }
        return file.has("probe")
                ? Optional.of(new PlotState.Pyramid(file.number("probe"), file.integer("level")))
                : Optional.empty();
    }
}
