package lagrange.animation;

import java.util.ArrayList;
import java.util.List;
import lagrange.mode.Area;
import lagrange.mode.PortableMath;
import lagrange.mode.Placement;
import lagrange.mode.Words;

/**
 * The user's keyframes and the rules they keep: at most {@link #MAX_KEYFRAMES}, every one
 * {@link Keyframe#userMade user-made} (radius from {@link #MIN_RADIUS} to {@link #maxRadius}, channels in 0..255),
 * centred inside the window, and times at or after 0, strictly increasing, on a grid of
 * 1 / {@link #STEPS_PER_SECOND} seconds (times k / 10 are the same double for the same k, so
 * round-off never brings two together). A small mutable model owned by {@link AnimationModel}.
 *
 * <p>Edits that could break a rule return "" when done, else the reason they were refused (and
 * change nothing). Indices must name an existing keyframe ({@link IndexOutOfBoundsException}).
 */
public final class KeyframeTrack {

    /** At most this many keyframes, so that digits select every one and the global blend stays tame. */
    public static final int MAX_KEYFRAMES = 10;
    /** Seconds between a new keyframe and the last one. */
    public static final double KEYFRAME_SPACING = 1;
    /** Times move in steps of 1 / STEPS_PER_SECOND seconds. */
    public static final int STEPS_PER_SECOND = 10;
    /** The smallest radius, so that a disk can still be grabbed. */
    public static final double MIN_RADIUS = 5;
    /**
     * The largest radius is the area's shorter side over this: a disk then covers at most about a
     * tenth of the area, so that there is always room to click beside it.
     */
    public static final double SIDE_PER_MAX_RADIUS = 4;

    private final Area area;
    private final List<Keyframe> keyframes = new ArrayList<>();

    /** No keyframes yet; their centres will stay inside {@code area}. */
    public KeyframeTrack(Area area) {
        this.area = area;
    }

    /**
     * Replaces every keyframe by these; or says why not and changes nothing: more than
     * {@link #MAX_KEYFRAMES}, a centre off the stage, a radius outside
     * {@link #MIN_RADIUS}..{@link #maxRadius}, a channel outside 0..255, or times not on the
     * grid, below 0 or not strictly increasing. A centre on the stage but outside the area is
     * moved in, and {@code placement} records it, to be said.
     */
    public String restore(List<Keyframe> newKeyframes, Placement placement) {
        if (newKeyframes.size() > MAX_KEYFRAMES) {
            return "keyframes: at most " + MAX_KEYFRAMES + " keyframes, not " + newKeyframes.size();
        }
        List<Keyframe> restored = new ArrayList<>();
        for (Keyframe k : newKeyframes) {
            int i = restored.size();
            String refused = placement.refusal(i, k.x(), k.y());
            if (refused.isEmpty()) {
                refused = refusal(i, k, i == 0 ? null : newKeyframes.get(i - 1));
            }
            if (!refused.isEmpty()) {
                return refused;
            }
            double[] centre = placement.place(i, k.x(), k.y());
            restored.add(k.withPosition(centre[0], centre[1]));
        }
        keyframes.clear();
        keyframes.addAll(restored);
        return "";
    }

    /** Why keyframe i, after {@code previous} (null for the first), breaks a rule; or "". */
    private String refusal(int i, Keyframe k, Keyframe previous) {
        String field = "keyframes[" + i + "]";
        if (!(k.radius() >= MIN_RADIUS && k.radius() <= maxRadius())) {
            return field + ".radius is " + Words.number(k.radius()) + ": a keyframe's radius is " + Words.number(MIN_RADIUS)
                    + " to " + Words.number(maxRadius()) + " pixels";
        }
        try {
            Keyframe.userMade(k.time(), k.x(), k.y(), k.radius(), k.red(), k.green(), k.blue(), k.angle());
        } catch (IllegalArgumentException channel) {
            return field + ": " + channel.getMessage();
        }
        if (k.time() < 0 || onGrid(k.time()) != k.time()) {
            return field + ".time is " + Words.number(k.time()) + " s: times are at or after 0, on a grid of "
                    + 1.0 / STEPS_PER_SECOND + " s";
        }
        if (previous != null && !(k.time() > previous.time())) {
            return field + ".time is " + Words.number(k.time()) + " s, not after keyframe " + (i - 1) + " at "
                    + Words.number(previous.time()) + " s: times stay distinct and in order";
        }
        return "";
    }

    /** The area the keyframes' centres stay in. */
    public Area area() {
        return area;
    }

    /** A snapshot of the keyframes in time order (unmodifiable). */
    public List<Keyframe> keyframes() {
        return List.copyOf(keyframes);
    }

    /** How many keyframes there are. */
    public int size() {
        return keyframes.size();
    }

    /** Keyframe i. */
    public Keyframe get(int i) {
        return keyframes.get(i);
    }

    /**
     * The keyframe whose disk holds (x, y) with the nearest centre, or -1; of stacked keyframes
     * (centres equally near) the one drawn on top, the last.
     */
    public int hit(double x, double y) {
        int hit = -1;
        double nearest = Double.POSITIVE_INFINITY;
        for (int i = 0; i < keyframes.size(); i++) {
            Keyframe keyframe = keyframes.get(i);
            double distance = Math.hypot(x - keyframe.x(), y - keyframe.y());
            if (keyframe.contains(x, y) && distance <= nearest) {
                hit = i;
                nearest = distance;
            }
        }
        return hit;
    }

    /** Adds a {@link KeyframeStyle#newKeyframe} at (x, y) (clamped into the window), 1 s after the last, the first at 0 s. */
    public String add(double x, double y) {
        if (keyframes.size() == MAX_KEYFRAMES) {
            return "at most " + MAX_KEYFRAMES + " keyframes: BACKSPACE deletes the selected one";
        }
        if (!area.contains(x, y, KeyframeStyle.DEFAULT_RADIUS)) {
            return "click in the drawing area, not on the text or the timeline, to add a keyframe";
        }
        double time = keyframes.isEmpty() ? 0 : onGrid(keyframes.get(keyframes.size() - 1).time() + KEYFRAME_SPACING);
        keyframes.add(KeyframeStyle.newKeyframe(keyframes.size(), time, area.clampX(x), area.clampY(y)));
        return "";
    }

    /** Moves keyframe i to (x, y), clamped into the window. */
    public void move(int i, double x, double y) {
        keyframes.set(i, keyframes.get(i).withPosition(area.clampX(x), area.clampY(y)));
    }

    /** The largest radius: the area's shorter side over {@link #SIDE_PER_MAX_RADIUS}, and at least {@link #MIN_RADIUS}. */
    public double maxRadius() {
        double shorter = Math.min(area.right() - area.left(), area.bottom() - area.top());
        return Math.max(MIN_RADIUS, shorter / SIDE_PER_MAX_RADIUS);
    }

    /** Grows keyframe i's radius by {@code step} pixels (shrinks if negative), refused outside {@link #MIN_RADIUS}..{@link #maxRadius}. */
    public String resize(int i, double step) {
        double radius = keyframes.get(i).radius() + step;
        if (!(radius >= MIN_RADIUS)) {
            return "keyframe " + i + " is as small as it gets (radius at least " + PortableMath.round(MIN_RADIUS) + " pixels)";
        }
        if (radius > maxRadius()) {
            return "keyframe " + i + " is as large as it gets (radius at most " + PortableMath.round(Math.floor(maxRadius()))
                    + " pixels, so that there is room beside it)";
        }
        keyframes.set(i, keyframes.get(i).withRadius(radius));
        return "";
    }

    /** Gives keyframe i the palette's next colour ({@link KeyframeStyle#recoloured}). */
    public void recolour(int i) {
        keyframes.set(i, KeyframeStyle.recoloured(keyframes.get(i)));
    }

    /**
     * Turns keyframe i by {@code radians}. Angles are not wrapped into one turn: a step past
     * 360 degrees must not make the blend spin a whole turn back.
     */
    public void turn(int i, double radians) {
        keyframes.set(i, keyframes.get(i).withAngle(keyframes.get(i).angle() + radians));
    }

    /** Moves keyframe i one grid step later (+1) or earlier (-1), refused onto a neighbour's time or before 0. */
    public String retime(int i, int step) {
        if (step != 1 && step != -1) {
            throw new IllegalArgumentException("step is " + step + ": a keyframe moves one step, +1 or -1");
        }
        double moved = onGrid(keyframes.get(i).time() + (double) step / STEPS_PER_SECOND);
        int neighbour = i + step;
        if (moved < 0) {
            return "keyframe " + i + " is at 0 s: the timeline starts there";
        }
        if (neighbour >= 0 && neighbour < keyframes.size() && keyframes.get(neighbour).time() == moved) {
            return "keyframe " + i + " cannot move to " + moved + " s: keyframe " + neighbour
                    + " is there, and times stay distinct and in order";
        }
        keyframes.set(i, keyframes.get(i).withTime(moved));
        return "";
    }

    /**
     * The keyframe whose centre lies within {@code distance} of keyframe i's, the nearest, or -1:
     * the one a keyframe was dragged onto.
     */
    public int under(int i, double distance) {
        int under = -1;
        double nearest = distance;
        for (int j = 0; j < keyframes.size(); j++) {
            double apart = Math.hypot(keyframes.get(j).x() - keyframes.get(i).x(),
                    keyframes.get(j).y() - keyframes.get(i).y());
            if (j != i && apart <= nearest) {
                under = j;
                nearest = apart;
            }
        }
        return under;
    }

    /** Deletes keyframe i; the others keep their times. */
    public void remove(int i) {
        keyframes.remove(i);
    }

    /** The grid time nearest t: k / STEPS_PER_SECOND. */
    private static double onGrid(double t) {
        return (double) PortableMath.round(t * STEPS_PER_SECOND) / STEPS_PER_SECOND;
    }

}
