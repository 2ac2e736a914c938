package lagrange.fuzz;

import java.lang.reflect.InvocationHandler;
import java.lang.reflect.Proxy;
import lagrange.draw.Canvas;
import lagrange.window.Layout;

/**
 * A canvas that draws nothing, so that a fuzz target can hold a file's first frame to the
 * budget: the views compute what they show (the curves, the pyramid, the polynomial of the
 * samples) when they draw, not when a file is read. It is the stage's size, measures a text at
 * 7 units a character, and keeps every default of {@link Canvas} (no layer).
 */
final class BlankCanvas {

    private static final float CHARACTER_WIDTH = 7;
    private static final float ASCENT = 11;
    private static final float DESCENT = 3;

    private BlankCanvas() {
    }

    static Canvas of() {
        InvocationHandler blank = (proxy, method, arguments) -> {
            if (method.isDefault()) {
                return InvocationHandler.invokeDefault(proxy, method, arguments);
            }
            return switch (method.getName()) {
                case "width", "height" -> Layout.STAGE;
                case "textWidth" -> CHARACTER_WIDTH * ((String) arguments[0]).length();
                case "textAscent" -> ASCENT;
                case "textDescent" -> DESCENT;
                case "hashCode" -> System.identityHashCode(proxy);
                case "equals" -> proxy == arguments[0];
                case "toString" -> "a blank canvas";
                default -> null; // every other method is a void drawing call
            };
        };
        return (Canvas) Proxy.newProxyInstance(Canvas.class.getClassLoader(), new Class<?>[] {Canvas.class}, blank);
    }
}
