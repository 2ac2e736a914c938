package lagrange.sketch;

import java.io.File;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.util.List;
import lagrange.animation.AnimationModel;
import lagrange.curve.SubdivisionCurve;
import lagrange.files.OpenOrder;
import lagrange.files.ReadProblem;
import lagrange.files.Snapshot;
import lagrange.files.SnapshotReader;
import lagrange.plot.FunctionPlot;
import lagrange.samples.FunctionSamples;

/**
 * Opens a snapshot's or an example's JSON into its mode: by path (the sketch's argument), or the
 * next of data/examples/ and pictures/ ('o'). A file that cannot be read, or that its mode's
 * model refuses, changes nothing; either way the result says which file, and what was wrong.
 * Opening never writes a file.
 */
final class Opener {

    /** Which view the file opened in (-1 when it did not open), and what to tell the user. */
    record Opened(int view, String message) {
    }

    private final File examples;
    private final File pictures;
    private final List<View> views;
    private File last;

    Opener(File examples, File pictures, List<View> views) {
        this.examples = examples;
        this.pictures = pictures;
        this.views = views;
    }

    /** The file after the one 'o' opened last. */
    Opened next() {
        List<File> files = OpenOrder.files(examples, pictures);
        if (files.isEmpty()) {
            return new Opened(-1, "nothing to open: no JSON files in " + examples + " or " + pictures);
        }
        last = OpenOrder.next(files, last);
        return open(last);
    }

    Opened open(File file) {
        String name = file.getParentFile() == null ? file.getName()
                : file.getParentFile().getName() + "/" + file.getName();
        String text;
        try {
            text = Files.readString(file.toPath(), StandardCharsets.UTF_8);
        } catch (IOException | RuntimeException unreadable) {
            return refused(name, file.exists() ? "cannot be read" : "does not exist");
        }
        Object tree;
        try {
            tree = JsonTree.parse(text);
        } catch (RuntimeException invalid) {
            return refused(name, "is not valid JSON: " + invalid.getMessage());
        }
        try {
            Snapshot snapshot = SnapshotReader.read(tree);
            int view = viewOf(snapshot);
            String refusal = restore(views.get(view).mode(), snapshot);
            if (!refusal.isEmpty()) {
                return refused(name, refusal);
            }
            return new Opened(view, "opened " + name + (snapshot.title().isEmpty() ? "" : ": " + snapshot.title()));
        } catch (ReadProblem problem) {
            return refused(name, problem.getMessage());
        }
    }

    private static Opened refused(String name, String why) {
        return new Opened(-1, "cannot open " + name + ": " + why + "; nothing changed");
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
