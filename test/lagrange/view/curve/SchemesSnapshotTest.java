package lagrange.view.curve;

import static lagrange.view.curve.CurveSchemeFixtures.CLICKS;
import static lagrange.view.curve.CurveSchemeFixtures.curveThrough;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import lagrange.curve.Scheme;
import lagrange.curve.SubdivisionCurve;
import lagrange.files.Json;
import lagrange.view.Offscreen;
import org.junit.jupiter.api.Test;
import processing.data.JSONObject;

/** The curve view's snapshot: which schemes it holds, with their settings, and Catmull-Rom restored from it. */
class SchemesSnapshotTest {

    @Test
    void theSnapshotHoldsTheSchemes() {
        SubdivisionCurve curve = curveThrough(CLICKS, "uj]");
        JSONObject json = JSONObject.parse(new SubdivisionCurveView(curve, Offscreen.FONTS).snapshot().toString());
        assertEquals("centripetal", json.getString("parametrization"));
        assertTrue(json.getJSONObject("jSpline").getBoolean("shown"));
        assertEquals(0.75, json.getJSONObject("jSpline").getDouble("s"));
        assertFalse(json.getBoolean("global"));
        assertFalse(json.hasKey("catmullRom"), "hidden: absent");
        curve.key('c', 0, 0);
        assertTrue(JSONObject.parse(new SubdivisionCurveView(curve, Offscreen.FONTS).snapshot().toString()).getBoolean("catmullRom"), "shown: true");
        curve.key('u', 0, 0);
        curve.key('j', 0, 0);
        curve.key('g', 0, 0);
        json = JSONObject.parse(new SubdivisionCurveView(curve, Offscreen.FONTS).snapshot().toString());
        assertEquals("uniform", json.getString("parametrization"));
        assertFalse(json.getJSONObject("jSpline").getBoolean("shown"));
        assertTrue(json.getBoolean("global"));
        curve.key('u', 0, 0);
        assertEquals("chordal", JSONObject.parse(new SubdivisionCurveView(curve, Offscreen.FONTS).snapshot().toString()).getString("parametrization"));
    }

    /** Snapped, read back and restored: Catmull-Rom shown again, and the same JSON. */
    @Test
    void catmullRomComesBackFromItsSnapshot() throws lagrange.files.ReadProblem {
        SubdivisionCurve curve = curveThrough(CLICKS, "c");
        lagrange.files.JsonObject json = new SubdivisionCurveView(curve, Offscreen.FONTS).snapshot();
        lagrange.files.Snapshot.Curve read = (lagrange.files.Snapshot.Curve) lagrange.files.SnapshotReader.read(
                Json.parse(json.toString()));
        SubdivisionCurve reopened = curveThrough(new int[0][], "");
        assertEquals("", reopened.restore(read.state()));
        assertTrue(reopened.settings().shows(Scheme.CATMULL_ROM));
        assertEquals(json.toString(), new SubdivisionCurveView(reopened, Offscreen.FONTS).snapshot().toString());
    }
}
