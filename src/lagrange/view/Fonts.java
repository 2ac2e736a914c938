package lagrange.view;

import lagrange.draw.Face;

/**
 * The program's text faces, DejaVu Sans and DejaVu Sans Mono at their sizes in stage units,
 * named so that every surface loads the same faces and the text fits the same on each.
 */
public final class Fonts {

    /** The body text's size in stage units. */
    static final int BODY = 14;

    /**
     * The body text, on the stage and in the column: 14 units, so that on a 1920 x 1080 projector
     * (1.8 pixels a unit with {@code --present}) it is 25 pixels high, above the 24 a hall needs.
     */
    public final Face text = new Face(Face.SANS, false, BODY);
    public final Face heading = new Face(Face.SANS, true, 16);
    /** The lecture's code, fixed width so that its indentation stays: 11 units, 20 pixels projected. */
    public final Face code = new Face(Face.MONO, false, 11);
    /** For the few words in the picture's box, which is 61 pixels wide. */
    public final Face small = new Face(Face.SANS, false, 10);
}
