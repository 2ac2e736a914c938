package lagrange.mode;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class GrabTest {

    @Test
    void theGrabbedSpotStaysUnderTheMouse() {
        Grab grab = new Grab();
        assertFalse(grab.isHeld());
        assertEquals(-1, grab.index());
        grab.take(3, 105, 98, 100, 100);
        assertTrue(grab.isHeld());
        assertEquals(3, grab.index());
        assertEquals(195, grab.x(200), "5 pixels right of the centre, as taken");
        assertEquals(302, grab.y(300), "2 pixels above it");
        grab.end();
        assertFalse(grab.isHeld());
        assertEquals(-1, grab.index());
    }

    @Test
    void thingZeroCanBeTakenANegativeIndexCannot() {
        Grab grab = new Grab();
        grab.take(0, 0, 0, 0, 0);
        assertTrue(grab.isHeld());
        assertThrows(IllegalArgumentException.class, () -> grab.take(-1, 0, 0, 0, 0));
        assertEquals(0, grab.index(), "a refused take changes nothing");
    }
}
