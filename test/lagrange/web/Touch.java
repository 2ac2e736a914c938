package lagrange.web;

import java.time.Duration;
import org.openqa.selenium.WebDriver;
import org.openqa.selenium.interactions.PointerInput;
import org.openqa.selenium.interactions.Sequence;

/**
 * A finger on the page: WebDriver's touch pointer, which the browser reports as pointer events
 * of type "touch", as a phone's or a tablet's screen does.
 */
final class Touch {

    private Touch() {
    }

    /** A tap at (x, y) of the viewport. */
    static Sequence tap(WebDriver driver, int[] at) {
        PointerInput finger = new PointerInput(PointerInput.Kind.TOUCH, "finger");
        return new Sequence(finger, 0)
                .addAction(finger.createPointerMove(Duration.ZERO, PointerInput.Origin.viewport(), at[0], at[1]))
                .addAction(finger.createPointerDown(PointerInput.MouseButton.LEFT.asArg()))
                .addAction(finger.createPointerUp(PointerInput.MouseButton.LEFT.asArg()));
    }

    /** A finger put down at {@code from}, moved to {@code to} in {@code steps} moves, and lifted. */
    static Sequence drag(WebDriver driver, int[] from, int[] to, int steps) {
        PointerInput finger = new PointerInput(PointerInput.Kind.TOUCH, "finger");
        Sequence drag = new Sequence(finger, 0)
                .addAction(finger.createPointerMove(Duration.ZERO, PointerInput.Origin.viewport(), from[0], from[1]))
                .addAction(finger.createPointerDown(PointerInput.MouseButton.LEFT.asArg()));
        for (int i = 1; i <= steps; i++) {
            drag.addAction(finger.createPointerMove(Duration.ofMillis(30), PointerInput.Origin.viewport(),
                    from[0] + (to[0] - from[0]) * i / steps, from[1] + (to[1] - from[1]) * i / steps));
        }
        return drag.addAction(finger.createPointerUp(PointerInput.MouseButton.LEFT.asArg()));
    }
}
