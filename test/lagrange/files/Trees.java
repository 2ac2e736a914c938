package lagrange.files;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/** Plain JSON trees written compactly in tests: whole numbers become Doubles, as a parser gives them. */
final class Trees {

    private Trees() {
    }

    /** An object from name, value, name, value, ...; null values allowed. */
    static Map<String, Object> obj(Object... namesAndValues) {
        Map<String, Object> map = new LinkedHashMap<>();
        for (int i = 0; i < namesAndValues.length; i += 2) {
            map.put((String) namesAndValues[i], value(namesAndValues[i + 1]));
        }
        return map;
    }

    static List<Object> list(Object... items) {
        List<Object> list = new ArrayList<>();
        for (Object item : items) {
            list.add(value(item));
        }
        return list;
    }

    private static Object value(Object v) {
        return v instanceof Number n ? (Object) n.doubleValue() : v;
    }

    /** A copy of {@code tree} with field {@code name} set to {@code value} (removed if value is REMOVE). */
    static Map<String, Object> with(Map<String, Object> tree, String name, Object value) {
        Map<String, Object> copy = new LinkedHashMap<>(tree);
        if (value == REMOVE) {
            copy.remove(name);
        } else {
            copy.put(name, value(value));
        }
        return copy;
    }

    static final Object REMOVE = new Object();

    /** The lecture's plot as the sketch writes it, in format 1. */
    static Map<String, Object> plot() {
        return obj("format", 1, "mode", "function plot",
                "constraints", list(obj("t", 10, "y", 500), obj("t", 100, "y", 300), obj("t", 200, "y", 200)),
                "n", 2, "selected", 1, "method", "iterative");
    }

    static Map<String, Object> curve() {
        return obj("format", 1, "mode", "curve by subdivision",
                "points", list(obj("x", 100, "y", 200), obj("x", 300, "y", 250)), "levels", 4);
    }

    static Map<String, Object> keyframe(double time, double angle) {
        return obj("time", time, "x", 100, "y", 200, "radius", 20, "red", 230, "green", 57, "blue", 70,
                "angle", angle);
    }

    static Map<String, Object> animation(Object... keyframes) {
        return obj("format", 1, "mode", "animation", "scheme", "local", "time", 0.5, "playing", true,
                "selected", 0, "keyframes", list(keyframes));
    }
}
