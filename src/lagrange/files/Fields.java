package lagrange.files;

import java.util.List;
import java.util.Map;
import java.util.Optional;

/**
 * The fields of one JSON object, read as the types a snapshot needs, each check naming the
 * field's path in the file ({@code keyframes[3].radius}). The object is the plain tree a JSON
 * parser gives: {@link Map} for objects, {@link List} for arrays, {@link Double} for numbers,
 * {@link String}, {@link Boolean} and null.
 */
final class Fields {

    private final Map<?, ?> object;
    /** The object's own path, "" for the file's top level. */
    private final String path;

    private Fields(Map<?, ?> object, String path) {
        this.object = object;
        this.path = path;
    }

    /** The file's top level, which must be an object. */
    static Fields top(Object tree) throws ReadProblem {
        if (!(tree instanceof Map<?, ?> map)) {
            throw new ReadProblem("", "is not a JSON object {...}");
        }
        return new Fields(map, "");
    }

    private String pathOf(String name) {
        return path.isEmpty() ? name : path + "." + name;
    }

    boolean has(String name) {
        return object.get(name) != null;
    }

    private Object required(String name) throws ReadProblem {
        Object value = object.get(name);
        if (value == null) {
            throw new ReadProblem(pathOf(name), object.containsKey(name) ? "is null" : "is missing");
        }
        return value;
    }

    /** A finite number. */
    double number(String name) throws ReadProblem {
        Object value = required(name);
        if (!(value instanceof Double number)) {
            throw wrongType(name, value, "a number");
        }
        if (!Double.isFinite(number)) {
            throw new ReadProblem(pathOf(name), "is " + number + ": a number here must be finite");
        }
        return number;
    }

    /** A whole number in the range of int. */
    int integer(String name) throws ReadProblem {
        double number = number(name);
        if (number != Math.rint(number) || Math.abs(number) > Integer.MAX_VALUE) {
            throw new ReadProblem(pathOf(name), "is " + number + ": it must be a whole number");
        }
        return (int) number;
    }

    String string(String name) throws ReadProblem {
        Object value = required(name);
        if (!(value instanceof String text)) {
            throw wrongType(name, value, "a text");
        }
        return text;
    }

    boolean bool(String name) throws ReadProblem {
        Object value = required(name);
        if (!(value instanceof Boolean bool)) {
            throw wrongType(name, value, "true or false");
        }
        return bool;
    }

    /** An index where -1, null or no field at all mean none (files have written each): -1 then. */
    int indexOrNone(String name) throws ReadProblem {
        return has(name) ? integer(name) : -1;
    }

    /** One of {@code choices}, as written. */
    String choice(String name, List<String> choices) throws ReadProblem {
        String text = string(name);
        if (!choices.contains(text)) {
            throw new ReadProblem(pathOf(name), "is \"" + text + "\": it must be one of " + choices);
        }
        return text;
    }

    /** The objects of an array, each with its path ({@code name[i]}). */
    List<Fields> objects(String name) throws ReadProblem {
        Object value = required(name);
        if (!(value instanceof List<?> items)) {
            throw wrongType(name, value, "an array [...]");
        }
        Fields[] objects = new Fields[items.size()];
        for (int i = 0; i < objects.length; i++) {
            String itemPath = pathOf(name) + "[" + i + "]";
            if (!(items.get(i) instanceof Map<?, ?> item)) {
                throw new ReadProblem(itemPath, "is " + describe(items.get(i)) + ", not an object {...}");
            }
            objects[i] = new Fields(item, itemPath);
        }
        return List.of(objects);
    }

    /** The finite numbers of an array, each checked with its path ({@code name[i]}). */
    List<Double> numbers(String name) throws ReadProblem {
        Object value = required(name);
        if (!(value instanceof List<?> items)) {
            throw wrongType(name, value, "an array [...]");
        }
        Double[] numbers = new Double[items.size()];
        for (int i = 0; i < numbers.length; i++) {
            String itemPath = pathOf(name) + "[" + i + "]";
            if (!(items.get(i) instanceof Double number) || !Double.isFinite(number)) {
                throw new ReadProblem(itemPath, "is " + describe(items.get(i)) + ", not a finite number");
            }
            numbers[i] = number;
        }
        return List.of(numbers);
    }

    /** A nested object, or empty when the field is absent or null. */
    Optional<Fields> optionalObject(String name) throws ReadProblem {
        if (!has(name)) {
            return Optional.empty();
        }
        Object value = object.get(name);
        if (!(value instanceof Map<?, ?> nested)) {
            throw wrongType(name, value, "an object {...}");
        }
        return Optional.of(new Fields(nested, pathOf(name)));
    }

    /** The path a problem with field {@code name} names. */
    ReadProblem problem(String name, String reason) {
        return new ReadProblem(pathOf(name), reason);
    }

    private ReadProblem wrongType(String name, Object value, String wanted) {
        return new ReadProblem(pathOf(name), "is " + describe(value) + ", not " + wanted);
    }

    private static String describe(Object value) {
        if (value instanceof String text) {
            return "the text \"" + text + "\"";
        }
        if (value instanceof List) {
            return "an array";
        }
        if (value instanceof Map) {
            return "an object";
        }
        return String.valueOf(value);
    }
}
