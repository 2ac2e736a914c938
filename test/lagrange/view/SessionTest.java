package lagrange.view;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.File;
import java.nio.file.Path;
import java.util.List;
import lagrange.draw.Canvas;
import lagrange.window.Arguments;
import lagrange.window.Layout;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import processing.awt.PGraphicsJava2D;

/**
 * The sketch as every shell runs it, driven as a shell drives it: events in the canvas's pixels,
 * keys as {@link Key}s, frames drawn on an offscreen canvas of a window's size.
 */
class SessionTest {

    @TempDir
    Path pictures;

    private Session session;

    @BeforeEach
    void lectureSketch() {
        session = new Session(new File("data"), pictures.toFile(), Arguments.LECTURE_LESSON, "wo");
    }

    /** A frame on a window {@code width} x {@code height}; the shot when one was asked for. */
    private Session.Shot frame(int width, int height, long millis) {
        PGraphicsJava2D g = Offscreen.canvas();
        g.setSize(width, height);
        Canvas canvas = Offscreen.on(g);
        g.beginDraw();
        Session.Shot shot = session.draw(canvas, millis);
        g.endDraw();
        return shot;
    }

    @Test
    void theShellsKeysAreLeftToItAndTheRestAreTheSessions() {
        assertFalse(session.key(Key.typed('w')), "w writes the page: the shell's");
        assertFalse(session.key(Key.typed('o')));
        assertTrue(session.key(Key.typed('r')), "r is the plot's");
        assertTrue(session.key(Key.coded(Key.LEFT)), "an arrow is the mode's");
        assertEquals(0, session.modeIndex(), "no key of the shell's changed the mode");
    }

    @Test
    void tabGoesToTheNextModeAndRoundAgain() {
        List<String> names = new java.util.ArrayList<>();
        for (int i = 0; i < 5; i++) {
            names.add(session.modeName());
            session.key(Key.typed(Key.TAB));
        }
        assertEquals(List.of("function plot", "curve by subdivision", "animation", "function samples", "function plot"), names);
    }

    @Test
    void aSnapIsTheNextFrameWithoutTheNoticeAndOnlyThatOne() {
        session.notice("snapped pictures/P000.jpg", 0);
        assertTrue(session.messages(0).contains("snapped"));
        session.key(Key.typed('p'));
        assertFalse(session.messages(0).contains("snapped"), "no picture shows an earlier snap's notice");
        Session.Shot shot = frame(600, 600, 0);
        assertNotNull(shot);
        assertEquals("function plot", shot.data().get("mode"));
        assertTrue(shot.svg().contains("<svg"), "the same frame as SVG");
        assertEquals(600, shot.layout().width());
        assertNull(frame(600, 600, 16), "one snap, one shot");
    }

    @Test
    void aKeyActsWhereThePointerIsOnTheStage() {
        frame(1200, 1200, 0); // the stage twice its size: a pixel is half a stage unit
        Layout layout = session.layout();
        assertEquals(2, layout.scale(), 1e-12);
        double x = layout.stageX() + 2 * 300;
        double y = layout.stageY() + 2 * 250;
        session.move(x, y);
        session.key(Key.typed('.')); // all five in use: '.' adds a point at the pointer
        List<?> constraints = (List<?>) session.snapshot().get("constraints");
        assertEquals(6, constraints.size());
        java.util.Map<?, ?> added = (java.util.Map<?, ?>) constraints.get(5);
        assertEquals(300.0, ((Number) added.get("t")).doubleValue(), 1e-9);
        assertEquals(250.0, ((Number) added.get("y")).doubleValue(), 1e-9);
    }

    @Test
    void aPressOffTheStageIsOnNoDrawing() {
        session.key(Key.typed('v')); // the pyramid: a panel, so a column beside the stage in a wide window
        frame(1920, 1080, 0);
        Layout layout = session.layout();
        assertTrue(layout.hasColumn());
        double pointX = layout.stageX() + layout.scale() * 100; // constraint 1 is at t = 100, y = 300
        double pointY = layout.stageY() + layout.scale() * 300;
        session.press(layout.columnX() + 10, pointY);
        session.release();
        assertTrue(session.status().contains("selected: none"), session.status());
        session.press(pointX, pointY);
        session.release();
        assertTrue(session.status().contains("selected: 1"), session.status());
    }

    @Test
    void theLessonStartsStepsAndLeavesByItsKeys() {
        session.key(Key.typed('l'));
        assertTrue(session.inLesson());
        Object first = session.snapshot().get("lesson");
        session.key(Key.typed('n'));
        assertFalse(first.toString().equals(session.snapshot().get("lesson").toString()), "n steps to another page");
        session.key(Key.coded(Key.PAGE_UP));
        assertEquals(first.toString(), session.snapshot().get("lesson").toString(), "PAGE UP steps back");
        session.key(Key.typed('l'));
        assertFalse(session.inLesson());
    }

    /** The texts a frame of this size draws in its column, beside or below the stage. */
    private List<String> columnTexts(int width, int height, long millis) {
        DrawnScene drawn = new DrawnScene(width, height);
        session.draw(drawn, millis);
        double top = session.layout().wide() ? 0 : session.layout().columnY();
        double left = session.layout().wide() ? session.layout().columnX() : 0;
        return drawn.texts.stream().filter(t -> t.left() >= left && t.top() >= top).map(DrawnScene.Text::text).toList();
    }

    @Test
    void hHidesTheModesPanelsBesideTheStageAndShowsThemAgain() {
        assertTrue(columnTexts(1280, 720, 0).stream().anyMatch(t -> t.startsWith("Lagrange's form")), "shown at first");
        assertTrue(session.key(Key.typed('h')), "h is the session's, in every mode");
        List<String> hidden = columnTexts(1280, 720, 16);
        assertEquals(List.of(HiddenPanelsHint.TEXT), hidden, "the column says how to bring them back");
        session.key(Key.typed(Key.TAB));
        session.key(Key.typed(Key.TAB)); // the animation: hidden still, as 'h' is no mode's
        assertEquals(List.of(HiddenPanelsHint.TEXT), columnTexts(1280, 720, 32));
        session.key(Key.typed('H'));
        assertTrue(columnTexts(1280, 720, 48).contains("No keyframes yet"), "H shows them again, as h");
    }

    @Test
    void inASquareWindowHSaysWhyItDoesNothing() {
        session.key(Key.typed('v'));
        List<String> band = columnTexts(600, 600, 0);
        session.key(Key.typed('h'));
        assertTrue(session.messages(16).contains(ModePanelsToggle.NARROW_WINDOW), session.messages(16));
        assertEquals(band, columnTexts(600, 600, 16), "the band below the stage is as it was");
        assertTrue(columnTexts(1280, 720, 32).stream().anyMatch(t -> t.startsWith("Neville's pyramid")),
                "a window made wide later shows the panels: h changed nothing");
    }

    @Test
    void inTheLessonHHidesTheModesPanelsAndNotTheCaption() {
        session.key(Key.typed('l'));
        List<String> shown = columnTexts(1280, 720, 0);
        session.key(Key.typed('h'));
        List<String> hidden = columnTexts(1280, 720, 16);
        assertTrue(session.inLesson(), "h leaves the lesson on");
        assertTrue(hidden.contains(HiddenPanelsHint.TEXT));
        assertTrue(hidden.size() > 1 && shown.containsAll(hidden.subList(0, hidden.size() - 1)), "the caption stays: " + hidden);
        assertTrue(shown.size() > hidden.size(), "the samples' figures went: " + shown);
    }
}
