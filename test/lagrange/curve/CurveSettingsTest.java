package lagrange.curve;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import lagrange.Subdivision.Parametrization;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

class CurveSettingsTest {

    private final CurveSettings settings = new CurveSettings();

    @Test
    void startsWithTheLecturesChordalCurveAloneAndJareksS() {
        assertEquals(Parametrization.CHORDAL, settings.parametrization());
        assertTrue(settings.shows(Scheme.LECTURE));
        assertFalse(settings.shows(Scheme.J_SPLINE));
        assertFalse(settings.shows(Scheme.GLOBAL));
        assertEquals(0.5, settings.s());
    }

    @Test
    void theTValuesCycleChordalCentripetalUniform() {
        settings.nextParametrization();
        assertEquals(Parametrization.CENTRIPETAL, settings.parametrization());
        settings.nextParametrization();
        assertEquals(Parametrization.UNIFORM, settings.parametrization());
        settings.nextParametrization();
        assertEquals(Parametrization.CHORDAL, settings.parametrization());
    }

    @Test
    void sStepsByQuartersAndStaysWithinMinusOneAndThree() {
        assertTrue(settings.stepS(1));
        assertEquals(0.75, settings.s());
        int steps = 0;
        while (settings.stepS(1)) {
            steps++;
        }
        assertEquals(9, steps, "from 0.75 to 3 in quarters");
        assertEquals(3, settings.s());
        assertFalse(settings.stepS(1));
        assertEquals(3, settings.s(), "a refused step leaves s");
        while (settings.stepS(-1)) {
            steps--;
        }
        assertEquals(-1, settings.s());
        assertFalse(settings.stepS(-1));
        assertEquals(-1, settings.s());
        assertEquals(-1, CurveSettings.MIN_S);
        assertEquals(3, CurveSettings.MAX_S);
    }

    @Test
    void fromAFilesSOffTheQuartersTheKeysGoToTheNextQuarter() {
        settings.restore(Parametrization.CHORDAL, 0.33, true, false, false);
        assertEquals(0.33, settings.s(), "as the file wrote it");
        assertTrue(settings.stepS(1));
        assertEquals(0.5, settings.s(), "the next quarter above, Jarek's");
        settings.restore(Parametrization.CHORDAL, 0.33, true, false, false);
        assertTrue(settings.stepS(-1));
        assertEquals(0.25, settings.s(), "the next quarter below");
        settings.restore(Parametrization.CHORDAL, -0.9, true, false, false);
        assertTrue(settings.stepS(-1));
        assertEquals(-1, settings.s());
        settings.restore(Parametrization.CHORDAL, 2.9, true, false, false);
        assertTrue(settings.stepS(1));
        assertEquals(3, settings.s());
        assertFalse(settings.stepS(1));
        assertEquals("", CurveSettings.refusal(-1));
        assertEquals("", CurveSettings.refusal(3));
        assertEquals("jSpline.s is 7: the J-spline is drawn for s from -1 to 3", CurveSettings.refusal(7));
        assertEquals("jSpline.s is -1.01: the J-spline is drawn for s from -1 to 3", CurveSettings.refusal(-1.01));
    }

    @Test
    void theJSplineAndTheGlobalCurveToggleButTheLecturesStays() {
        settings.toggle(Scheme.J_SPLINE);
        assertTrue(settings.shows(Scheme.J_SPLINE));
        settings.toggle(Scheme.GLOBAL);
        settings.toggle(Scheme.J_SPLINE);
        assertFalse(settings.shows(Scheme.J_SPLINE));
        assertTrue(settings.shows(Scheme.GLOBAL));
        assertThrows(IllegalArgumentException.class, () -> settings.toggle(Scheme.LECTURE));
        assertTrue(settings.shows(Scheme.LECTURE));
    }

    @ParameterizedTest(name = "s = {0}: ''{1}''")
    @CsvSource(value = {"0, four-point", "0.5, Jarek's", "1, cubic B-spline", "1.5, quintic B-spline",
        "0.25, ''", "-1, ''", "2, ''", "3, ''", "1.25, ''", "0.75, ''"})
    void theSValuesWithANameInThePaperGetIt(double s, String name) {
        assertEquals(name, CurveSettings.name(s));
    }

    @ParameterizedTest(name = "{0} is written {1}")
    @CsvSource({"0, 0", "-1, -1", "3, 3", "0.5, 0.5", "2.75, 2.75", "-0.25, -0.25"})
    void sIsWrittenWithoutATrailingZero(double s, String written) {
        assertEquals(written, CurveSettings.format(s));
    }

    @Test
    void theTValuesAreNamedInLowerCase() {
        assertEquals("chordal", CurveSettings.name(Parametrization.CHORDAL));
        assertEquals("centripetal", CurveSettings.name(Parametrization.CENTRIPETAL));
        assertEquals("uniform", CurveSettings.name(Parametrization.UNIFORM));
    }
}
