package lagrange.files;

import static lagrange.files.Trees.REMOVE;
import static lagrange.files.Trees.animation;
import static lagrange.files.Trees.curve;
import static lagrange.files.Trees.keyframe;
import static lagrange.files.Trees.list;
import static lagrange.files.Trees.obj;
import static lagrange.files.Trees.plot;
import static lagrange.files.Trees.with;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Map;
import java.util.Optional;
import lagrange.Neville.Method;
import lagrange.animation.AnimationModel;
import lagrange.animation.AnimationState;
import lagrange.animation.Keyframe;
import lagrange.animation.KeyframeBlend.Scheme;
import lagrange.curve.CurveState;
import lagrange.curve.SubdivisionCurve;
import lagrange.plot.FunctionPlot;
import lagrange.plot.PlotState;
import org.junit.jupiter.api.Test;

class SnapshotReaderTest {

    private static PlotState plotOf(Object tree) throws ReadProblem {
        return ((Snapshot.Plot) SnapshotReader.read(tree)).state();
    }

    private static CurveState curveOf(Object tree) throws ReadProblem {
        return ((Snapshot.Curve) SnapshotReader.read(tree)).state();
    }

    private static AnimationState animationOf(Object tree) throws ReadProblem {
        return ((Snapshot.Animation) SnapshotReader.read(tree)).state();
    }

    /** The problem reading {@code tree} raises: its field and, in its message, the reason. */
    private static ReadProblem problem(Object tree) {
        return assertThrows(ReadProblem.class, () -> SnapshotReader.read(tree));
    }

    private static void assertProblem(String field, String reasonPart, Object tree) {
        ReadProblem p = problem(tree);
        assertEquals(field, p.field(), p.getMessage());
        assertTrue(p.reason().contains(reasonPart), p.getMessage());
        assertEquals(field.isEmpty() ? p.reason() : field + " " + p.reason(), p.getMessage());
    }

    @Test
    void theModesNamesAreTheModelsOwn() {
        assertEquals(new FunctionPlot(600, 600).name(), SnapshotReader.PLOT);
        assertEquals(new SubdivisionCurve(600, 600).name(), SnapshotReader.CURVE);
        assertEquals(new AnimationModel(600, 600).name(), SnapshotReader.ANIMATION);
    }

    @Test
    void aPlotReadsEveryField() throws ReadProblem {
        assertEquals(new PlotState(List.of(new PlotState.Constraint(10, 500), new PlotState.Constraint(100, 300),
                new PlotState.Constraint(200, 200)), 2, 1, Method.ITERATIVE, Optional.empty()), plotOf(plot()));
        assertEquals(Method.RECURSIVE, plotOf(with(plot(), "method", "recursive")).method());
    }

    @Test
    void noSelectionIsMinusOneNullOrNoFieldAtAll() throws ReadProblem {
        assertEquals(-1, plotOf(with(plot(), "selected", -1)).selected());
        assertEquals(-1, plotOf(with(plot(), "selected", null)).selected());
        assertEquals(-1, plotOf(with(plot(), "selected", REMOVE)).selected());
        assertEquals(-1, animationOf(with(animation(), "selected", REMOVE)).selected());
    }

    @Test
    void thePyramidViewIsOnWhenProbeAndLevelAreThere() throws ReadProblem {
        Map<String, Object> on = with(with(plot(), "probe", 150.5), "level", 2);
        assertEquals(Optional.of(new PlotState.Pyramid(150.5, 2)), plotOf(on).pyramid());
        // what the view derives from the rest is not read
        assertEquals(plotOf(on), plotOf(with(with(on, "tableau", "anything"), "weights", list())));
        assertProblem("level", "needs both", with(plot(), "probe", 150));
        assertProblem("probe", "needs both", with(plot(), "level", 2));
        assertProblem("level", "whole number", with(on, "level", 1.5));
    }

    @Test
    void aCurveReadsItsPointsLevelAndSchemes() throws ReadProblem {
        CurveState plain = curveOf(curve());
        assertEquals(new CurveState(List.of(new CurveState.Point(100, 200), new CurveState.Point(300, 250)), 4,
                "chordal", Optional.empty(), false), plain);
        Map<String, Object> schemes = with(with(with(curve(), "parametrization", "uniform"),
                "jSpline", obj("shown", true, "s", 1.5)), "global", true);
        assertEquals(new CurveState(plain.points(), 4, "uniform", Optional.of(new CurveState.JSpline(true, 1.5)), true),
                curveOf(schemes));
        assertFalse(curveOf(with(curve(), "global", false)).global());
        assertEquals("centripetal", curveOf(with(curve(), "parametrization", "centripetal")).parametrization());
        assertProblem("parametrization", "one of [chordal, centripetal, uniform]",
                with(curve(), "parametrization", "Chordal"));
        assertProblem("jSpline.s", "is missing", with(curve(), "jSpline", obj("shown", true)));
        assertProblem("jSpline", "not an object", with(curve(), "jSpline", true));
        assertProblem("global", "not true or false", with(curve(), "global", "yes"));
    }

    @Test
    void anAnimationReadsItsKeyframesSchemeTimeAndPlaying() throws ReadProblem {
        AnimationState state = animationOf(animation(keyframe(0, 90), keyframe(1.5, -45)));
        assertEquals(Scheme.LOCAL, state.scheme());
        assertEquals(0.5, state.time());
        assertTrue(state.playing());
        assertEquals(0, state.selected());
        assertEquals(new Keyframe(1.5, 100, 200, 20, 230, 57, 70, -Math.PI / 4), state.keyframes().get(1));
        assertEquals(Scheme.GLOBAL, animationOf(with(animation(), "scheme", "global")).scheme());
        assertFalse(animationOf(with(animation(), "playing", false)).playing());
    }

    @Test
    void formatOneAnglesAreDegreesAsTheWindowShowsThemOrRadiansByName() throws ReadProblem {
        assertEquals(Math.PI / 2, animationOf(animation(keyframe(0, 90))).keyframes().get(0).angle(), 1e-15);
        Map<String, Object> radians = with(keyframe(0, 0), "angle", REMOVE);
        radians.put("angleRadians", 0.25);
        assertEquals(0.25, animationOf(animation(radians)).keyframes().get(0).angle());
        radians.put("angle", 0.25);
        assertProblem("keyframes[0].angle", "given twice", animation(radians));
    }

    @Test
    void filesWrittenBeforeFormatsAreReadWithTheirAnglesInRadians() throws ReadProblem {
        Map<String, Object> legacy = with(animation(keyframe(0, 0.75)), "format", REMOVE);
        assertEquals(0.75, animationOf(legacy).keyframes().get(0).angle());
        assertEquals(2, plotOf(with(plot(), "format", REMOVE)).n());
    }

    @Test
    void anUnknownFormatSaysSo() {
        assertProblem("format", "is 2: this sketch reads format 1", with(plot(), "format", 2));
        assertProblem("format", "whole number", with(plot(), "format", 1.5));
    }

    @Test
    void anUnknownModeSaysWhichModesThereAre() {
        assertProblem("mode", "\"painting\": the modes are \"function plot\"", with(plot(), "mode", "painting"));
        assertProblem("mode", "is missing", with(plot(), "mode", REMOVE));
    }

    @Test
    void theTitleIsShownWhenThereIsOne() throws ReadProblem {
        assertEquals("", SnapshotReader.read(plot()).title());
        assertEquals("Part A", SnapshotReader.read(with(plot(), "title", "Part A")).title());
        assertProblem("title", "not a text", with(plot(), "title", 3));
    }

    @Test
    void aMissingOrWrongTypedFieldIsNamedByItsPath() throws ReadProblem {
        assertProblem("", "not a JSON object", list(1, 2));
        assertProblem("n", "is missing", with(plot(), "n", REMOVE));
        assertProblem("n", "is null", with(plot(), "n", null));
        assertProblem("n", "is the text \"5\", not a number", with(plot(), "n", "5"));
        assertProblem("n", "is true, not a number", with(plot(), "n", true));
        assertProblem("n", "whole number", with(plot(), "n", 2.5));
        assertProblem("n", "whole number", with(plot(), "n", 1e10));
        assertProblem("n", "whole number", with(plot(), "n", 2147483648.0));
        assertEquals(Integer.MAX_VALUE, plotOf(with(plot(), "n", 2147483647.0)).n(), "read; the plot refuses it");
        assertProblem("method", "is 3.0, not a text", with(plot(), "method", 3));
        assertProblem("method", "one of [recursive, iterative]", with(plot(), "method", "quick"));
        assertProblem("constraints", "is an object, not an array", with(plot(), "constraints", obj()));
        assertProblem("constraints[1]", "is an array, not an object", with(plot(), "constraints",
                list(obj("t", 1, "y", 2), list())));
        assertProblem("constraints[0]", "is 5.0, not an object", with(plot(), "constraints", list(5)));
        assertProblem("constraints[0].y", "is missing", with(plot(), "constraints", list(obj("t", 1))));
        assertProblem("points[1].x", "is missing", with(curve(), "points", list(obj("x", 1, "y", 2), obj("y", 2))));
        assertProblem("keyframes[0].radius", "is missing",
                animation(with(keyframe(0, 0), "radius", REMOVE)));
        assertProblem("playing", "is the text \"no\", not true or false", with(animation(), "playing", "no"));
        assertProblem("scheme", "one of [global, local]", with(animation(), "scheme", "spline"));
        assertProblem("levels", "is missing", with(curve(), "levels", REMOVE));
    }

    @Test
    void aNumberThatIsNotFiniteIsRefused() {
        assertProblem("constraints[0].t", "is NaN: a number here must be finite",
                with(plot(), "constraints", list(obj("t", Double.NaN, "y", 2))));
        assertProblem("time", "is Infinity", with(animation(), "time", Double.POSITIVE_INFINITY));
        assertProblem("keyframes[0].angle", "is -Infinity", animation(keyframe(0, Double.NEGATIVE_INFINITY)));
        assertProblem("probe", "is NaN", with(with(plot(), "probe", Double.NaN), "level", 1));
    }
}
