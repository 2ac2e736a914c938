package lagrange.files;

import lagrange.animation.AnimationState;
import lagrange.curve.CurveState;
import lagrange.plot.PlotState;
import lagrange.samples.SamplesState;

/**
 * A file read whole and checked: which mode it opens in, that mode's state, and its title (an
 * example's {@code "title"}, "" for a snapshot, which has none).
 */
public sealed interface Snapshot {

    /** The text the window shows for the file, "" if it has none. */
    String title();

    /** A function plot's file. */
    record Plot(String title, PlotState state) implements Snapshot {
    }

    /** A curve's file. */
    record Curve(String title, CurveState state) implements Snapshot {
    }

    /** A function-samples file. */
    record Samples(String title, SamplesState state) implements Snapshot {
    }

    /** An animation's file. */
    record Animation(String title, AnimationState state) implements Snapshot {
    }
}
