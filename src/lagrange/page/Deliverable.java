package lagrange.page;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.EnumMap;
import java.util.List;
import java.util.Map;

/**
 * The parts of the project as the lecture asks for them to be handed in, and what belongs to
 * each: the snapshots of its mode, and its own source files. Part A is Neville's algorithm on the
 * function plot, Part B the curve; the animation and the samples follow, as the sketch's other
 * modes. The algorithm itself is listed first, on its own, as "the Neville code"; snapshots of
 * no part come last.
 */
enum Deliverable {

    NEVILLE("neville", "Neville's algorithm", null, null,
            List.of("Neville", "Validation", "LagrangeWeights", "SampleRounds", "ScaledDouble", "ScaledTableau")),
    PART_A("part-a", "Part A: Neville's algorithm on the function plot, and its pyramid", "function plot", "plot",
            List.of()),
    PART_B("part-b", "Part B: the curve by subdivision", "curve by subdivision", "curve",
            List.of("Subdivision", "NevilleScheme", "Refinement", "JSpline", "CatmullRom")),
    ANIMATION("animation", "The animation: keyframes blended by Neville's algorithm", "animation", "animation",
            List.of()),
    SAMPLES("samples", "Function samples: the polynomial through a function's samples", "function samples", "samples",
            List.of("Nodes")),
    /** No part: the snapshots whose JSON is missing or broken, or of a mode this page does not know. */
    OTHER("other", "Other snapshots", null, null, List.of());

    /** The core package's folder, where the algorithms live beside the modes' folders. */
    private static final String CORE = "lagrange/";

    /** The id of its section on the page and in the listing. */
    final String id;
    /** Its section's heading. */
    final String heading;
    /** The mode its snapshots are of, as a snapshot's JSON names it; null for the algorithm alone. */
    private final String mode;
    /** The folder name its model and its view have, in whatever package (lagrange/plot/, .../view/plot/). */
    private final String folder;
    /** Its files of the core package, by class name, in the order a reader should meet them. */
    private final List<String> coreClasses;

    Deliverable(String id, String heading, String mode, String folder, List<String> coreClasses) {
        this.id = id;
        this.heading = heading;
        this.mode = mode;
        this.folder = folder;
        this.coreClasses = coreClasses;
    }

    /** The parts that have a mode and so snapshots, in the page's order. */
    static List<Deliverable> withSnapshots() {
        return List.of(PART_A, PART_B, ANIMATION, SAMPLES);
    }

    /** What the part's mode is called in the window, for the page's "snap one" hint. */
    String mode() {
        return mode;
    }

    /**
     * Whether the source file at {@code path} (relative to src/, '/' between folders) is this
     * part's own: one of its core classes, or any file in a folder named as its mode's.
     */
    boolean owns(String path) {
        if (isCore(path)) {
            return coreClasses.contains(coreClass(path));
        }
        return folder != null && path.endsWith(".java") && ("/" + path).contains("/" + folder + "/");
    }

    /** The order of its files in the listing: its core classes as listed (Neville.java first), then by path. */
    Comparator<String> order() {
        return Comparator.comparingInt((String path) -> isCore(path) ? coreClasses.indexOf(coreClass(path))
                : coreClasses.size()).thenComparing(Comparator.naturalOrder());
    }

    private static boolean isCore(String path) {
        return path.startsWith(CORE) && path.indexOf('/', CORE.length()) < 0 && path.endsWith(".java");
    }

    private static String coreClass(String path) {
        return path.substring(CORE.length(), path.length() - ".java".length());
    }

    /**
     * The snapshots of each part that has a mode, in the order given (newest first stays newest
     * first), then those of {@link #OTHER} when there are any. A snapshot's mode is where its
     * caption begins ({@link Caption#of}: the mode, then ", ...").
     */
    static Map<Deliverable, List<SnapshotList.Entry>> sort(List<SnapshotList.Entry> snapshots) {
        Map<Deliverable, List<SnapshotList.Entry>> parts = new EnumMap<>(Deliverable.class);
        for (Deliverable part : withSnapshots()) {
            parts.put(part, new ArrayList<>());
        }
        for (SnapshotList.Entry snapshot : snapshots) {
            parts.computeIfAbsent(ofCaption(snapshot.caption().get(0)), other -> new ArrayList<>()).add(snapshot);
        }
        return parts;
    }

    private static Deliverable ofCaption(String summary) {
        for (Deliverable part : withSnapshots()) {
            if (summary.equals(part.mode) || summary.startsWith(part.mode + ", ")) {
                return part;
            }
        }
        return OTHER;
    }
}
