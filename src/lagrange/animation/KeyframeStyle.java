package lagrange.animation;

/**
 * What a new keyframe looks like: the defaults vary from one keyframe to the next (colour from a
 * small palette, radius, a turn of the angle), so that a fresh animation already shows every
 * attribute being blended.
 */
public final class KeyframeStyle {

    /** The radius of even-numbered new keyframes, pixels. */
    public static final double DEFAULT_RADIUS = 20;
    /** How much larger odd-numbered new keyframes are, pixels. */
    public static final double RADIUS_VARIATION = 12;
    /** How much each new keyframe is turned from the previous one: 45 degrees. */
    public static final double ANGLE_TURN = Math.PI / 4;

    /** Red, green, blue of the palette that new keyframes and 'c' cycle through. */
    private static final double[][] PALETTE = {
        {230, 57, 70},   // red
        {244, 162, 97},  // orange
        {42, 157, 143},  // teal
        {69, 123, 157},  // blue
        {131, 56, 236},  // purple
    };

    private KeyframeStyle() {
    }

    /** How many colours the palette has. */
    static int paletteSize() {
        return PALETTE.length;
    }

    /**
     * The default keyframe number {@code index} (0 for the first) at (x, y) and {@code time}:
     * palette colour index mod 5, radius 20 or 32, angle index * 45 degrees.
     *
     * @throws IllegalArgumentException if index is negative or a number is not finite
     */
    public static Keyframe newKeyframe(int index, double time, double x, double y) {
        if (index < 0) {
            throw new IllegalArgumentException("index is " + index + ": keyframes are numbered from 0");
        }
        double[] colour = PALETTE[index % PALETTE.length];
        return Keyframe.userMade(time, x, y, DEFAULT_RADIUS + RADIUS_VARIATION * (index % 2),
                colour[0], colour[1], colour[2], ANGLE_TURN * index);
    }

    /** The keyframe in the palette's next colour; the first colour if its colour is not in the palette. */
    public static Keyframe recoloured(Keyframe keyframe) {
        int next = 0;
        for (int i = 0; i < PALETTE.length; i++) {
            if (keyframe.red() == PALETTE[i][0] && keyframe.green() == PALETTE[i][1]
                    && keyframe.blue() == PALETTE[i][2]) {
                next = (i + 1) % PALETTE.length;
            }
        }
        double[] colour = PALETTE[next];
        return keyframe.withColor(colour[0], colour[1], colour[2]);
    }
}
