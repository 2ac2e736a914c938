package lagrange.view;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * JSON trees as {@code Json.parse} gives them (maps, lists, strings, numbers, booleans, null):
 * every path into one, a copy with the value at a path replaced or removed, and the tree written
 * back as JSON text.
 */
final class JsonTrees {

    /** The value that {@link #with} takes as "remove the member or item at the path". */
    static final Object REMOVE = new Object();

    private JsonTrees() {
    }

    /** Every path from the root to a value: keys of objects and indices of arrays. */
    static List<List<Object>> paths(Object tree, List<Object> at, List<List<Object>> into) {
        if (tree instanceof Map<?, ?> map) {
            map.forEach((key, value) -> {
                List<Object> path = new ArrayList<>(at);
                path.add(key);
                into.add(path);
                paths(value, path, into);
            });
        } else if (tree instanceof List<?> list) {
            for (int i = 0; i < list.size(); i++) {
                List<Object> path = new ArrayList<>(at);
                path.add(i);
                into.add(path);
                paths(list.get(i), path, into);
            }
        }
        return into;
    }

    /** A copy of {@code tree} with the value at {@code path} replaced (or removed). */
    @SuppressWarnings("unchecked")
    static Object with(Object tree, List<Object> path, Object value) {
        if (path.isEmpty()) {
            return value;
        }
        Object key = path.get(0);
        List<Object> rest = path.subList(1, path.size());
        if (tree instanceof Map<?, ?> map) {
            Map<Object, Object> copy = new LinkedHashMap<>((Map<Object, Object>) map);
            if (rest.isEmpty() && value == REMOVE) {
                copy.remove(key);
            } else {
                copy.put(key, with(map.get(key), rest, value));
            }
            return copy;
        }
        List<Object> copy = new ArrayList<>((List<Object>) tree);
        int i = (Integer) key;
        if (rest.isEmpty() && value == REMOVE) {
            copy.remove(i);
        } else {
            copy.set(i, with(copy.get(i), rest, value));
        }
        return copy;
    }

    /** The tree as JSON text. */
    static String json(Object tree) {
        if (tree instanceof Map<?, ?> map) {
            List<String> members = new ArrayList<>();
            map.forEach((k, v) -> members.add(json(k) + ": " + json(v)));
            return "{" + String.join(", ", members) + "}";
        }
        if (tree instanceof List<?> list) {
            return "[" + String.join(", ", list.stream().map(JsonTrees::json).toList()) + "]";
        }
        if (tree instanceof String text) {
            StringBuilder quoted = new StringBuilder("\"");
            text.chars().forEach(c -> quoted.append(c == '"' || c == '\\' ? "\\" + (char) c
                    : c < 0x20 ? String.format("\\u%04x", c) : String.valueOf((char) c)));
            return quoted.append('"').toString();
        }
        return String.valueOf(tree);
    }
}
