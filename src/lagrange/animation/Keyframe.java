package lagrange.animation;

import lagrange.Validation;

/**
 * One pose of the animated disk at one time: where it is (window pixels, y down), how big, what
 * colour and which way it points. A user-made keyframe and a blended pose are both keyframes; they
 * differ only in the ranges they keep.
 *
 * <p>The constructor accepts any finite numbers, because a blended pose may overshoot (a negative
 * radius, a channel above 255) where the polynomial swings between keyframes. {@link #userMade}
 * also requires what a user can make: radius &gt; 0 and channels in 0..255. {@link #clamped} is the
 * pose as it can be drawn.
 *
 * @param time seconds on the animation's timeline
 * @param x horizontal position, pixels from the left
 * @param y vertical position, pixels from the top
 * @param radius radius of the disk, pixels
 * @param red red channel, 0..255 for a drawable pose
 * @param green green channel, 0..255 for a drawable pose
 * @param blue blue channel, 0..255 for a drawable pose
 * @param angle orientation, radians (in window coordinates, y down, so positive turns clockwise)
 */
public record Keyframe(double time, double x, double y, double radius,
                       double red, double green, double blue, double angle) {

    /** The largest colour channel. */
    public static final double MAX_CHANNEL = 255;

    /** The attributes that are blended, each separately, in the order of {@link #attributes()}. */
    public enum Attribute {
        X, Y, RADIUS, RED, GREEN, BLUE, ANGLE;

        /** This attribute of the keyframe. */
        public double of(Keyframe keyframe) {
            return switch (this) {
                case X -> keyframe.x;
                case Y -> keyframe.y;
                case RADIUS -> keyframe.radius;
                case RED -> keyframe.red;
                case GREEN -> keyframe.green;
                case BLUE -> keyframe.blue;
                case ANGLE -> keyframe.angle;
            };
        }
    }

    /**
     * Checks that every number is finite.
     *
     * @throws IllegalArgumentException naming the first attribute that is NaN or infinite
     */
    public Keyframe {
        Validation.requireFinite(time, "time");
        Validation.requireFinite(x, "x");
        Validation.requireFinite(y, "y");
        Validation.requireFinite(radius, "radius");
        Validation.requireFinite(red, "red");
        Validation.requireFinite(green, "green");
        Validation.requireFinite(blue, "blue");
        Validation.requireFinite(angle, "angle");
    }

    /**
     * A keyframe as a user makes it: finite, radius &gt; 0, each channel in 0..255.
     *
     * @throws IllegalArgumentException naming the attribute out of range
     */
    public static Keyframe userMade(double time, double x, double y, double radius,
                                    double red, double green, double blue, double angle) {
        Keyframe keyframe = new Keyframe(time, x, y, radius, red, green, blue, angle);
        if (!(radius > 0)) {
            throw new IllegalArgumentException("radius is " + radius + ": a keyframe's disk needs a radius > 0");
        }
        requireChannel(red, "red");
        requireChannel(green, "green");
        requireChannel(blue, "blue");
        return keyframe;
    }

    /**
     * The pose with these attributes at {@code time}, in the order of {@link Attribute}.
     *
     * @throws IllegalArgumentException if there are not 7 attributes or one is not finite
     */
    public static Keyframe of(double time, double[] attributes) {
        if (attributes.length != Attribute.values().length) {
            throw new IllegalArgumentException("a keyframe has " + Attribute.values().length
                    + " attributes, not " + attributes.length);
        }
        return new Keyframe(time, attributes[0], attributes[1], attributes[2],
                attributes[3], attributes[4], attributes[5], attributes[6]);
    }

    /** x, y, radius, red, green, blue, angle: a fresh array, in the order of {@link Attribute}. */
    double[] attributes() {
        return new double[] {x, y, radius, red, green, blue, angle};
    }

    /** The pose as it can be drawn: radius at least 0, each channel clamped to 0..255. */
    public Keyframe clamped() {
        return new Keyframe(time, x, y, Math.max(0, radius),
                clampChannel(red), clampChannel(green), clampChannel(blue), angle);
    }

    /** The same pose at another time. */
    public Keyframe withTime(double newTime) {
        return new Keyframe(newTime, x, y, radius, red, green, blue, angle);
    }

    /** The same pose moved to (newX, newY). */
    public Keyframe withPosition(double newX, double newY) {
        return new Keyframe(time, newX, newY, radius, red, green, blue, angle);
    }

    /** The same pose with another radius. */
    public Keyframe withRadius(double newRadius) {
        return new Keyframe(time, x, y, newRadius, red, green, blue, angle);
    }

    /** The same pose in another colour. */
    public Keyframe withColor(double newRed, double newGreen, double newBlue) {
        return new Keyframe(time, x, y, radius, newRed, newGreen, newBlue, angle);
    }

    /** The same pose turned to another angle. */
    public Keyframe withAngle(double newAngle) {
        return new Keyframe(time, x, y, radius, red, green, blue, newAngle);
    }

    /** The orientation in degrees, as the window shows it ('a' turns 15), clockwise on the screen. */
    public double degrees() {
        return Math.toDegrees(angle);
    }

    /** Whether (px, py) lies on the disk (its border included). */
    public boolean contains(double px, double py) {
        return Math.hypot(px - x, py - y) <= radius;
    }

    private static double clampChannel(double channel) {
        return Math.min(MAX_CHANNEL, Math.max(0, channel));
    }

    private static void requireChannel(double channel, String name) {
        if (channel < 0 || channel > MAX_CHANNEL) {
            throw new IllegalArgumentException(name + " is " + channel + ": a colour channel must be in 0..255");
        }
    }
}
