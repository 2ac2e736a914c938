package lagrange.files;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import lagrange.curve.CurveState;

/**
 * A curve's fields: {@code points} [{x, y}, ...] and {@code levels}; and the schemes of issue
 * 12, each optional, with the defaults of the files written before them: {@code parametrization}
 * ("chordal"), {@code jSpline} {shown, s} (not in the file: the curve keeps its own), and
 * {@code global} (false); and issue 18's {@code catmullRom} (false).
 */
final class CurveReader {

    /** The lecture's curve's t-values, as the curve mode names them. */
    static final List<String> PARAMETRIZATIONS = List.of("chordal", "centripetal", "uniform");
    static final String DEFAULT_PARAMETRIZATION = "chordal";

    private CurveReader() {
    }

    static CurveState read(Fields file) throws ReadProblem {
        List<CurveState.Point> points = new ArrayList<>();
        for (Fields p : file.objects("points")) {
            points.add(new CurveState.Point(p.number("x"), p.number("y")));
        }
        int levels = file.integer("levels");
        String parametrization = file.has("parametrization")
                ? file.choice("parametrization", PARAMETRIZATIONS) : DEFAULT_PARAMETRIZATION;
        Optional<CurveState.JSpline> jSpline = Optional.empty();
        Optional<Fields> j = file.optionalObject("jSpline");
        if (j.isPresent()) {
            jSpline = Optional.of(new CurveState.JSpline(j.get().bool("shown"), j.get().number("s")));
        }
        boolean global = file.has("global") && file.bool("global");
        boolean catmullRom = file.has("catmullRom") && file.bool("catmullRom");
        return new CurveState(points, levels, parametrization, jSpline, global, catmullRom);
    }
}
