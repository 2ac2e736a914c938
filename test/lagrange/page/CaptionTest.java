package lagrange.page;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.List;
import lagrange.files.Json;
import lagrange.files.ReadProblem;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/** A snapshot's caption from its JSON, in every mode, with its title and lesson page. */
class CaptionTest {

    private static List<String> caption(String json) {
        try {
            return Caption.of(Json.parse(json));
        } catch (ReadProblem notJson) {
            throw new AssertionError(notJson);
        }
    }

    @ParameterizedTest
    @CsvSource(delimiter = '|', quoteCharacter = '`', value = {
        // the function plot: n, else the constraints; the method; the pyramid's probe and level
        "`{\"mode\": \"function plot\", \"n\": 5, \"constraints\": [{}, {}, {}, {}, {}, {}], \"method\": \"recursive\","
                + " \"probe\": 300, \"level\": 2}`"
                + " | function plot, 5 points, recursive, pyramid at t* = 300, level 2",
        "`{\"mode\": \"function plot\", \"constraints\": [{}], \"method\": \"iterative\", \"probe\": 12.5}`"
                + " | function plot, 1 point, iterative, pyramid at t* = 12.5",
        "`{\"mode\": \"function plot\", \"n\": \"5\", \"method\": 3, \"level\": 2}` | function plot",
        "`{\"mode\": \"function plot\", \"n\": 0, \"method\": \" \"}`                | function plot, 0 points",
        // issue 27, item 14: the explanation shown ('e'), as FunctionPlotView.snapshot writes it
        "`{\"mode\": \"function plot\", \"n\": 3, \"explain\": \"key idea\"}` | function plot, 3 points, explaining: key idea",
        // the curve: points, level, t-values, the J-spline when shown, the global polynomial when shown
        "`{\"mode\": \"curve by subdivision\", \"points\": [{}, {}], \"levels\": 5, \"parametrization\": \"chordal\","
                + " \"jSpline\": {\"shown\": true, \"s\": 0.5}, \"global\": true}`"
                + " | curve by subdivision, 2 points, level 5, chordal t-values, with the J-spline (s = 0.5),"
                + " with the global polynomial",
        "`{\"mode\": \"curve by subdivision\", \"points\": [], \"jSpline\": {\"shown\": false, \"s\": 0.5}, \"global\": false}`"
                + " | curve by subdivision, 0 points",
        "`{\"mode\": \"curve by subdivision\", \"jSpline\": {\"shown\": true}, \"global\": \"yes\"}`"
                + " | curve by subdivision, with the J-spline",
        // the Catmull-Rom curve when it is on, as SubdivisionCurveView.snapshot writes it
        "`{\"mode\": \"curve by subdivision\", \"points\": [{}, {}, {}], \"catmullRom\": true}`"
                + " | curve by subdivision, 3 points, with the Catmull-Rom curve",
        "`{\"mode\": \"curve by subdivision\", \"catmullRom\": \"true\"}` | curve by subdivision",
        // the animation: keyframes, scheme, time, playing
        "`{\"mode\": \"animation\", \"keyframes\": [{}, {}, {}], \"scheme\": \"global\", \"time\": 1.25, \"playing\": true}`"
                + " | animation, 3 keyframes, global polynomial, at t = 1.25 s, playing",
        "`{\"mode\": \"animation\", \"keyframes\": [{}], \"scheme\": \"local\", \"time\": 0, \"playing\": false}`"
                + " | animation, 1 keyframe, local cubic, at t = 0 s",
        "`{\"mode\": \"animation\", \"scheme\": \"spline\", \"playing\": true}` | animation, spline",
        // the function-samples mode, whose fields are said as they are
        "`{\"mode\": \"function samples\", \"function\": \"runge\", \"nodes\": \"chebyshev\", \"n\": 9}`"
                + " | function samples, f = runge, chebyshev nodes, n = 9",
        "`{\"mode\": \"function samples\", \"nodes\": [0, 0.5, 1]}` | function samples, 3 nodes",
        // a sample dragged off f, its offsets as FunctionSamplesView.snapshot writes them
        "`{\"mode\": \"function samples\", \"n\": 3, \"offsets\": [0, 0.25, 0]}`"
                + " | function samples, n = 3, 1 sample dragged off f (noisy data)",
        "`{\"mode\": \"function samples\", \"n\": 3, \"offsets\": [0.5, -0.25, 0]}`"
                + " | function samples, n = 3, 2 samples dragged off f (noisy data)",
        "`{\"mode\": \"function samples\", \"n\": 2, \"offsets\": [0, 0]}` | function samples, n = 2",
        // a mode this page does not know, and none
        "`{\"mode\": \"sculpture\", \"n\": 4}`                 | sculpture",
        "`{\"n\": 4}`                                          | a snapshot that names no mode",
        "`{\"mode\": 1}`                                       | a snapshot that names no mode",
        "`[1, 2]`                                              | its JSON holds no object {...}, so what it shows is unknown",
    })
    void saysTheModeAndWhatItShows(String json, String expected) {
        assertEquals(List.of(expected), caption(json));
    }

    @Test
    void addsTheTitleOfAnOpenedExampleAndTheLessonPage() {
        assertEquals(List.of("function plot, 4 points", "Practice problem 3", "lesson page 2 of 5: the weights"),
                caption("{\"mode\": \"function plot\", \"n\": 4, \"title\": \" Practice problem 3 \","
                        + " \"lesson\": {\"page\": 2, \"pages\": 5, \"caption\": \"the weights \"}}"));
        assertEquals(List.of("function plot", "lesson page 2"),
                caption("{\"mode\": \"function plot\", \"title\": \"  \", \"lesson\": {\"page\": 2, \"caption\": \" \"}}"));
        assertEquals(List.of("function plot", "lesson page"),
                caption("{\"mode\": \"function plot\", \"title\": 7, \"lesson\": {\"pages\": 5}}"), "no page: no 'of'");
        assertEquals(List.of("function plot"), caption("{\"mode\": \"function plot\", \"lesson\": \"page 2\"}"));
    }

    @ParameterizedTest
    @CsvSource({
        "300, 300",
        "-2, -2",
        "0.5, 0.5",
        "1.25, 1.25",
        "0.1234, 0.123",
        "0.0005, 0",
        "0.0015, 0.002",
        "1e20, 100000000000000000000",
    })
    void writesNumbersAsAPersonDoes(double value, String written) {
        assertEquals(written, Caption.number(value));
    }
}
