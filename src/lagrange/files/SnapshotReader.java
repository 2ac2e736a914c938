package lagrange.files;

/**
 * Reads a snapshot's or an example's JSON, given as a plain tree (see {@link Fields}), into the
 * state of its mode. It checks the file's shape (every field there, of its type, numbers
 * finite); the mode's model then checks the values by its own rules when it restores them.
 *
 * <p>Formats: a file with {@code "format": 1} is this sketch's; a file with no format field was
 * written before formats existed, and differs only in its keyframes' angles (see
 * {@link AnimationReader}). Any other format is refused by name, so that a newer file is not
 * read wrong.
 */
public final class SnapshotReader {

    /** The format the sketch writes and reads. */
    public static final int FORMAT = 1;

    /** The modes' names, as each mode's {@code name()} writes them into its snapshots. */
    public static final String PLOT = "function plot";
    public static final String CURVE = "curve by subdivision";
    public static final String ANIMATION = "animation";
    public static final String SAMPLES = "function samples";

    private SnapshotReader() {
    }

    /**
     * The file's mode, title and state.
     *
     * @throws ReadProblem naming the first field that is missing, of the wrong type, not finite,
     *     or not one of its choices; or an unknown format or mode
     */
    public static Snapshot read(Object tree) throws ReadProblem {
        Fields file = Fields.top(tree);
        boolean legacy = !file.has("format");
        if (!legacy && file.integer("format") != FORMAT) {
            throw file.problem("format", "is " + file.integer("format") + ": this sketch reads format " + FORMAT
                    + " and the files written before formats (with none)");
        }
        String title = file.has("title") ? file.string("title") : "";
        String mode = file.string("mode");
        return switch (mode) {
            case PLOT -> new Snapshot.Plot(title, PlotReader.read(file));
            case CURVE -> new Snapshot.Curve(title, CurveReader.read(file));
            case ANIMATION -> new Snapshot.Animation(title, AnimationReader.read(file, legacy));
            case SAMPLES -> new Snapshot.Samples(title, SamplesReader.read(file));
            default -> throw file.problem("mode", "is \"" + mode + "\": the modes are \"" + PLOT + "\", \""
                    + CURVE + "\", \"" + ANIMATION + "\" and \"" + SAMPLES + "\"");
        };
    }
}
