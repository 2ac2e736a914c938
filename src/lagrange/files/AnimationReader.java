package lagrange.files;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import lagrange.animation.AnimationState;
import lagrange.animation.Keyframe;
import lagrange.animation.KeyframeBlend.Scheme;

/**
 * An animation's fields: {@code keyframes} [{time, x, y, radius, red, green, blue, angle}, ...],
 * {@code scheme}, {@code time}, {@code playing} and {@code selected} (absent, null or -1 for none).
 *
 * <p>Angles: a keyframe gives exactly one of {@code angleRadians} (radians, in every format) and
 * {@code angle}, which is in degrees, as the window shows them ('a' turns 15 degrees), in format
 * 1, and in radians in the files written before formats, which had only it.
 */
final class AnimationReader {

    private static final List<String> SCHEMES = Arrays.stream(Scheme.values()).map(Scheme::label).toList();

    private AnimationReader() {
    }

    /** {@code legacy}: the file has no format field, so its {@code angle} is in radians. */
    static AnimationState read(Fields file, boolean legacy) throws ReadProblem {
        List<Keyframe> keyframes = new ArrayList<>();
        for (Fields k : file.objects("keyframes")) {
            keyframes.add(new Keyframe(k.number("time"), k.number("x"), k.number("y"), k.number("radius"),
                    k.number("red"), k.number("green"), k.number("blue"), angle(k, legacy)));
        }
        Scheme scheme = Scheme.valueOf(file.choice("scheme", SCHEMES).toUpperCase(Locale.ROOT));
        return new AnimationState(keyframes, scheme, file.number("time"), file.bool("playing"),
                file.indexOrNone("selected"));
    }

    private static double angle(Fields keyframe, boolean legacy) throws ReadProblem {
        if (keyframe.has("angleRadians") && keyframe.has("angle")) {
            throw keyframe.problem("angle", "is given twice, with angleRadians: give one of them");
        }
        if (keyframe.has("angleRadians")) {
            return keyframe.number("angleRadians");
        }
        double angle = keyframe.number("angle");
        return legacy ? angle : Math.toRadians(angle);
    }
}
