package lagrange.sketch;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import processing.data.JSONArray;
import processing.data.JSONObject;

/**
 * Processing's JSON as the plain tree {@link lagrange.files.SnapshotReader} reads, so that the
 * reader never sees Processing: objects as {@link Map}, arrays as {@link List}, every number as
 * a {@link Double}, null as null; texts and booleans as they are.
 */
final class JsonTree {

    private JsonTree() {
    }

    /** The tree of a JSON text. @throws RuntimeException (Processing's) if it is not a JSON object */
    static Object parse(String text) {
        return of(JSONObject.parse(text));
    }

    static Object of(Object json) {
        if (json instanceof JSONObject object) {
            Map<String, Object> map = new LinkedHashMap<>();
            for (Object key : object.keys()) {
                map.put((String) key, of(object.get((String) key)));
            }
            return map;
        }
        if (json instanceof JSONArray array) {
            List<Object> list = new ArrayList<>();
            for (int i = 0; i < array.size(); i++) {
                list.add(of(array.get(i)));
            }
            return list;
        }
        if (json instanceof Number number) {
            return number.doubleValue();
        }
        return JSONObject.NULL.equals(json) ? null : json;
    }
}
