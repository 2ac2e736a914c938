package lagrange.fuzz;

import java.util.List;
import lagrange.animation.AnimationModel;
import lagrange.curve.SubdivisionCurve;
import lagrange.files.Json;
import lagrange.files.Snapshot;
import lagrange.mode.Area;
import lagrange.plot.FunctionPlot;
import lagrange.samples.FunctionSamples;
import lagrange.view.Fonts;
import lagrange.view.Header;
import lagrange.view.NumberedDisk;
import lagrange.view.View;
import lagrange.view.animation.AnimationView;
import lagrange.view.curve.SubdivisionCurveView;
import lagrange.view.plot.FunctionPlotView;
import lagrange.view.samples.FunctionSamplesView;
import lagrange.window.Layout;

/**
 * The four modes as the window makes them (the stage's size, the same area for points), fresh
 * for each file, with the views that write their snapshots (lagrange.view, no renderer): what a
 * file opens into, and what the sketch would save of it with 'p'.
 */
final class Modes {

    private static final Fonts FONTS = new Fonts();

    private Modes() {
    }

    /**
     * A fresh mode for the snapshot, with the snapshot restored into it: the view (whose mode
     * holds the state) and the mode's refusal, "" when it took the state.
     */
    record Restored(View view, String refusal) {

        /** The snapshot the sketch writes of this state, as the JSON text of a file. */
        String written() {
            return Json.write(view.snapshot());
        }
    }

    /** Restores the snapshot into a fresh mode of its kind, as the window's Opener does. */
    static Restored restore(Snapshot snapshot) {
        Area points = Header.freeArea(Layout.STAGE, Layout.STAGE, NumberedDisk.DIAMETER / 2);
        if (snapshot instanceof Snapshot.Plot plot) {
            FunctionPlot mode = new FunctionPlot(Layout.STAGE, points);
            return new Restored(new FunctionPlotView(mode, FONTS), mode.restore(plot.state()));
        }
        if (snapshot instanceof Snapshot.Curve curve) {
            SubdivisionCurve mode = new SubdivisionCurve(points);
            return new Restored(new SubdivisionCurveView(mode, FONTS), mode.restore(curve.state()));
        }
        if (snapshot instanceof Snapshot.Samples samples) {
            FunctionSamples mode = new FunctionSamples(points);
            return new Restored(new FunctionSamplesView(mode, FONTS), mode.restore(samples.state()));
        }
        AnimationModel mode = AnimationView.model(Layout.STAGE, Layout.STAGE);
        return new Restored(new AnimationView(mode, FONTS, Layout.STAGE, Layout.STAGE),
                mode.restore(((Snapshot.Animation) snapshot).state()));
    }

    /** The modes' names as files give them. */
    static final List<String> NAMES = List.of(lagrange.files.SnapshotReader.PLOT, lagrange.files.SnapshotReader.CURVE,
            lagrange.files.SnapshotReader.ANIMATION, lagrange.files.SnapshotReader.SAMPLES);
}
