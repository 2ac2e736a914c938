package lagrange.view;

import java.io.File;
import java.util.List;
import lagrange.animation.AnimationModel;
import lagrange.files.Json;
import lagrange.files.JsonObject;
import lagrange.files.ReadProblem;
import lagrange.lesson.CommonDenominator;
import lagrange.lesson.Lesson;
import lagrange.lesson.PageNotes;
import lagrange.mode.Decimals;
import lagrange.mode.Mode;
import lagrange.plot.FunctionPlot;
import lagrange.plot.ProbeValues;

/**
 * A lesson on the window: which page is on, its notes, and what stepping does. Each step opens
 * the page's file again, so that a page a student changed comes back as written; a page that
 * cannot be read is said by name and stepped over by the next key, so the lesson goes on.
 */
public final class Presenter {

    /** The keys the header names on a page with an answer. */
    static final String KEYS = "n / b: next / back   ENTER: answer   l: leave";
    /** The keys the header names on a page with none: ENTER would do nothing there. */
    static final String KEYS_WITHOUT_ANSWER = "n / b: next / back   l: leave";
    /** What ENTER shows on a page with no answer, so that a key that does nothing still says so. */
    static final String NOTHING_TO_REVEAL = "This page has no answer to reveal: n goes on to the next page.";

    private final Fonts fonts;
    private Lesson lesson;
    private PageNotes notes = new PageNotes("", "", "");

    public Presenter(Fonts fonts) {
        this.fonts = fonts;
    }

    /**
     * The page a key asks for: +1 for PAGE DOWN (what presenters' remotes send) and n, -1 for
     * PAGE UP and b, 0 for any other key.
     */
    public static int direction(char key, int keyCode) {
        if (key == Key.CODED) {
            return keyCode == Key.PAGE_DOWN ? 1 : keyCode == Key.PAGE_UP ? -1 : 0;
        }
        return key == 'n' || key == 'N' ? 1 : key == 'b' || key == 'B' ? -1 : 0;
    }

    public boolean isOn() {
        return lesson != null;
    }

    /** Starts a lesson of these pages on its first; what opening it did, or why there is no lesson. */
    public Opener.Opened start(List<File> pages, String where, Opener opener) {
        if (pages.isEmpty()) {
            lesson = null;
            return new Opener.Opened(-1, "no lesson: " + where + " has no pages (.json files)");
        }
        lesson = new Lesson(pages);
        return open(opener);
    }

    public void leave() {
        lesson = null;
    }

    /** One page forward (+1) or back (-1), opened as written; at an end, says so. */
    public Opener.Opened step(int direction, Opener opener) {
        if (!lesson.step(direction)) {
            return new Opener.Opened(-1, direction > 0 ? "the last page: PAGE UP or b goes back, l leaves the lesson"
                    : "the first page: PAGE DOWN or n goes on");
        }
        return open(opener);
    }

    public void toggleReveal() {
        lesson.toggleReveal();
    }

    private Opener.Opened open(Opener opener) {
        File file = lesson.file();
        Opener.Opened opened = opener.open(file);
        if (opened.view() < 0) {
            notes = new PageNotes(file.getName(), "This page could not be opened; the next key goes on.", "");
            return opened;
        }
        try {
            notes = PageNotes.read(Json.read(file));
        } catch (ReadProblem problem) {
            notes = new PageNotes(file.getName(), "", "");
            String refusal = "cannot show the caption of " + file.getName() + ": " + problem.getMessage();
            System.err.println(refusal);
            return new Opener.Opened(opened.view(), refusal);
        }
        return new Opener.Opened(opened.view(), "");
    }

    /**
     * The header's line in a lesson: the page and the lesson's keys. The title is the caption's
     * heading, beside or below the stage, so that the keys always have room beside the picture.
     */
    public String line() {
        return "page " + lesson.page() + " of " + lesson.pages() + "    "
                + (notes.reveal().isEmpty() ? KEYS_WITHOUT_ANSWER : KEYS);
    }

    /**
     * The caption's panel, with the answer when revealed, computed from what {@code mode} shows
     * now; on a page with no answer, ENTER's toggle shows that there is none.
     */
    public Panel panel(Mode mode) {
        boolean answered = !notes.reveal().isEmpty();
        String reveal = !answered ? (lesson.revealed() ? NOTHING_TO_REVEAL : "")
                : lesson.revealed() ? answer(notes.reveal(), mode) : "ENTER shows the answer";
        boolean weightsWait = answered && !lesson.revealed() && notes.reveal().contains(PageNotes.WEIGHTS);
        return new CaptionPanel("Page " + lesson.page() + " of " + lesson.pages()
                + (notes.title().isEmpty() ? "" : ": " + notes.title()), notes.caption(), reveal,
                answered && lesson.revealed(), weightsWait, fonts);
    }

    /** The reveal with what the drawing computes put in for its marks. */
    static String answer(String reveal, Mode mode) {
        String answer = reveal;
        if (answer.contains(PageNotes.WEIGHTS)) {
            answer = answer.replace(PageNotes.WEIGHTS, weights(mode));
        }
        if (answer.contains(PageNotes.TIME_FRACTION)) {
            answer = answer.replace(PageNotes.TIME_FRACTION, timeFraction(mode));
        }
        return answer;
    }

    private static String weights(Mode mode) {
        if (mode instanceof FunctionPlot plot && plot.pyramid().isShown() && plot.pyramid().hasPolynomial()) {
            ProbeValues values = plot.pyramid().atProbe();
            double[] weights = new double[values.n()];
            for (int i = 0; i < weights.length; i++) {
                weights[i] = values.weight(i);
            }
            return CommonDenominator.of(weights) + " at t* = " + lagrange.plot.ShortNumbers.decimal(values.t());
        }
        return "(the weights need the pyramid: press v)";
    }

    private static String timeFraction(Mode mode) {
        if (mode instanceof AnimationModel animation && animation.lastTime() > animation.firstTime()) {
            double a = animation.firstTime();
            double b = animation.lastTime();
            double t = animation.time();
            return "(t - a)/(b - a) = (" + Decimals.fixed(t, 2) + " - "
                    + Decimals.fixed(a, 1) + ")/(" + Decimals.fixed(b, 1) + " - "
                    + Decimals.fixed(a, 1) + ") = " + Decimals.fixed((t - a) / (b - a), 3);
        }
        return "(two keyframes are needed)";
    }

    /** What a snapshot in the lesson says of it: the page, the pages and the caption. */
    public JsonObject json() {
        return new JsonObject().put("page", lesson.page()).put("pages", lesson.pages())
                .put("caption", notes.caption());
    }

    public String title() {
        return notes.title();
    }
}
