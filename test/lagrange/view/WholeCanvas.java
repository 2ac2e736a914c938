package lagrange.view;

import lagrange.draw.Canvas;

/**
 * Every call passed on to another canvas but {@link #newLayer}: it offers none, so a view
 * draws each frame whole, what a layer would keep included; the pictures a layer must not change.
 */
class WholeCanvas extends DelegatingCanvas {

    WholeCanvas(Canvas drawn) {
        super(drawn);
    }
}
