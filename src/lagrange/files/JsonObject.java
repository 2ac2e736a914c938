package lagrange.files;

import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * A JSON object being written, its fields in the order they were put: what a snapshot holds.
 * {@link #toString} is its text ({@link Json#write}); {@link #tree} the same plain tree
 * {@link Json#parse} gives for that text.
 */
public final class JsonObject {

    private final Map<String, Object> fields = new LinkedHashMap<>();

    /**
     * Puts a field, replacing one of that name in its place: a number, text, boolean, list of
     * such values, or another JsonObject (kept as its tree).
     *
     * @throws IllegalArgumentException for a number that is not finite, which JSON cannot hold
     */
    public JsonObject put(String name, Object value) {
        fields.put(name, tree(value));
        return this;
    }

    /** The value of a field as its tree holds it (numbers as Double), or null when absent. */
    public Object get(String name) {
        return fields.get(name);
    }

    /** Whether a field of that name is there. */
    public boolean has(String name) {
        return fields.containsKey(name);
    }

    public void remove(String name) {
        fields.remove(name);
    }

    /** The fields as the plain tree, unmodifiable. */
    public Map<String, Object> tree() {
        return Collections.unmodifiableMap(fields);
    }

    private static Object tree(Object value) {
        if (value instanceof JsonObject object) {
            return object.tree();
        }
        if (value instanceof Number number) {
            double d = number.doubleValue();
            if (!Double.isFinite(d)) {
                throw new IllegalArgumentException("JSON has no number " + d);
            }
            return d;
        }
        if (value instanceof double[] numbers) {
            return java.util.Arrays.stream(numbers).mapToObj(JsonObject::tree).toList();
        }
        if (value instanceof List<?> list) {
            return list.stream().map(JsonObject::tree).toList();
        }
        return value;
    }

    @Override
    public String toString() {
        return Json.write(fields);
    }
}
