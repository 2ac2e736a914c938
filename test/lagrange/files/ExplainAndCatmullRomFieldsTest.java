package lagrange.files;

import static lagrange.files.Trees.curve;
import static lagrange.files.Trees.plot;
import static lagrange.files.Trees.with;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import lagrange.curve.CurveState;
import lagrange.plot.Explanation;
import lagrange.plot.PlotState;
import org.junit.jupiter.api.Test;

/** Issue 18's fields: the plot's "explain" and the curve's "catmullRom", read back and refused by name. */
class ExplainAndCatmullRomFieldsTest {

    private static PlotState plotOf(Object tree) throws ReadProblem {
        return ((Snapshot.Plot) SnapshotReader.read(tree)).state();
    }

    private static CurveState curveOf(Object tree) throws ReadProblem {
        return ((Snapshot.Curve) SnapshotReader.read(tree)).state();
    }

    @Test
    void thePlotReadsWhichExplanationIsShown() throws ReadProblem {
        assertEquals(Explanation.OFF, plotOf(plot()).explain(), "absent: off");
        for (Explanation explanation : Explanation.values()) {
            if (explanation != Explanation.OFF) {
                assertEquals(explanation, plotOf(with(plot(), "explain", explanation.label())).explain());
            }
        }
    }

    @Test
    void anUnknownExplanationIsRefusedByName() {
        ReadProblem p = assertThrows(ReadProblem.class, () -> SnapshotReader.read(with(plot(), "explain", "off")));
        assertEquals("explain", p.field());
        assertEquals("is \"off\": it must be one of [key idea, uniqueness, recursive, iterative]", p.reason());
        ReadProblem typed = assertThrows(ReadProblem.class, () -> SnapshotReader.read(with(plot(), "explain", 3)));
        assertEquals("explain", typed.field());
    }

    @Test
    void theCurveReadsWhetherCatmullRomIsShown() throws ReadProblem {
        assertFalse(curveOf(curve()).catmullRom(), "absent: hidden");
        assertFalse(curveOf(with(curve(), "catmullRom", false)).catmullRom());
        assertTrue(curveOf(with(curve(), "catmullRom", true)).catmullRom());
        ReadProblem p = assertThrows(ReadProblem.class, () -> SnapshotReader.read(with(curve(), "catmullRom", "yes")));
        assertEquals("catmullRom", p.field());
    }
}
