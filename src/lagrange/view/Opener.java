package lagrange.view;

import lagrange.files.Json;
import java.io.File;
import java.util.List;
import lagrange.animation.AnimationModel;
import lagrange.curve.SubdivisionCurve;
import lagrange.files.DataFiles;
import lagrange.files.OpenOrder;
import lagrange.files.ReadProblem;
import lagrange.files.Snapshot;
import lagrange.files.SnapshotReader;
import lagrange.plot.FunctionPlot;
import lagrange.samples.FunctionSamples;

/**
 * Opens a snapshot's or an example's JSON into its mode: by path (the sketch's argument), or the
 * next of data/examples/ and pictures/ ('o'). A file that cannot be read, or that its mode's
 * model refuses, changes nothing; either way the result says which file, and what was wrong,
 * and a refusal also goes to the console (System.err), one line, for a terminal or a script.
 * Opening never writes a file.
 */
public final class Opener {

    /** Which view the file opened in (-1 when it did not open), and what to tell the user. */
    public record Opened(int view, String message) {
    }

    /**
     * A message is cut to this many characters once, here, so that no file's long title or text
     * is laid out again every frame; the message line shows about a hundred.
     */
    static final int MAX_MESSAGE = 200;

    private final File examples;
    private final File pictures;
    private final List<View> views;
    private File last;

    public Opener(File examples, File pictures, List<View> views) {
        this.examples = examples;
        this.pictures = pictures;
        this.views = views;
    }

    /** The file after the one 'o' opened last. */
    public Opened next() {
        // the examples file by file: the user's own data/examples/ and the built-in ones
        List<File> files = OpenOrder.files(DataFiles.jsonFiles(examples.getParentFile(), examples.getName()), pictures);
        if (files.isEmpty()) {
            return new Opened(-1, "nothing to open: no JSON files in " + examples + " or " + pictures);
        }
        last = OpenOrder.next(files, last);
        return open(last);
    }

    /** Opens {@code named}, or the built-in copy of a data/ path that is not on disk. */
    public Opened open(File named) {
        File file = DataFiles.named(named);
        String name = file.getParentFile() == null ? file.getName()
                : file.getParentFile().getName() + "/" + file.getName();
        try {
            Snapshot snapshot = SnapshotReader.read(Json.read(file));
            int view = viewOf(snapshot);
            String refusal = restore(views.get(view).mode(), snapshot);
            if (!refusal.isEmpty()) {
                return refused(name, refusal);
            }
            return new Opened(view, shortened("opened " + name
                    + (snapshot.title().isEmpty() ? "" : ": " + snapshot.title())));
        } catch (ReadProblem problem) {
            return refused(name, problem.getMessage());
        }
    }

    private static Opened refused(String name, String why) {
        String message = shortened("cannot open " + name + ": " + why) + "; nothing changed";
        System.err.println(message);
        return new Opened(-1, message);
    }

    private static String oneLine(String text) {
        return text.replaceAll("\\s+", " ");
    }

    /** The message on one line, cut to {@link #MAX_MESSAGE} characters. */
    static String shortened(String text) {
        String message = oneLine(text);
        return message.length() <= MAX_MESSAGE ? message : message.substring(0, MAX_MESSAGE - 1) + TextFit.ELLIPSIS;
    }

    /** The index of the view whose model opens this snapshot. */
    private int viewOf(Snapshot snapshot) {
        for (int i = 0; i < views.size(); i++) {
            Object mode = views.get(i).mode();
            if (snapshot instanceof Snapshot.Plot && mode instanceof FunctionPlot
                    || snapshot instanceof Snapshot.Curve && mode instanceof SubdivisionCurve
                    || snapshot instanceof Snapshot.Animation && mode instanceof AnimationModel
                    || snapshot instanceof Snapshot.Samples && mode instanceof FunctionSamples) {
                return i;
            }
        }
        throw new IllegalStateException("no view draws the mode of " + snapshot);
    }

    private static String restore(Object mode, Snapshot snapshot) {
        if (snapshot instanceof Snapshot.Plot plot) {
            return ((FunctionPlot) mode).restore(plot.state());
        }
        if (snapshot instanceof Snapshot.Curve curve) {
            return ((SubdivisionCurve) mode).restore(curve.state());
        }
        if (snapshot instanceof Snapshot.Samples samples) {
            return ((FunctionSamples) mode).restore(samples.state());
        }
        return ((AnimationModel) mode).restore(((Snapshot.Animation) snapshot).state());
    }
}
