package lagrange.web;

import java.util.ArrayList;
import java.util.List;
import lagrange.view.Key;

/**
 * The row of buttons a page shows under the drawing for a finger or a pen, which have no
 * keyboard: each button types one of the desktop's keys, so that every key with no gesture can
 * be reached (a finger's drag and tap do what the mouse does). The mode's own keys first, as its
 * help line names them, then the keys of every mode and of the lesson.
 */
public final class TouchKeys {

    /** One button: what it says, and the key it types. */
    public record Button(String label, Key key) {
    }

    /** The browser's own key: copy the link of what is shown to the clipboard. */
    public static final char LINK = 'k';

    private TouchKeys() {
    }

    /** The buttons for mode {@code mode} (0 plot, 1 curve, 2 animation, 3 samples), with the lesson's when one is on. */
    public static List<Button> of(int mode, boolean lesson) {
        List<Button> buttons = new ArrayList<>();
        buttons.add(button("mode \u21E5", Key.typed(Key.TAB)));
        buttons.addAll(switch (mode) {
            case 0 -> plot();
            case 1 -> curve();
            case 2 -> animation();
            case 3 -> samples();
            default -> List.of();
        });
        if (lesson) {
            buttons.add(button("\u2190 page", Key.typed('b')));
            buttons.add(button("page \u2192", Key.typed('n')));
            buttons.add(button("reveal", Key.typed(Key.ENTER)));
            buttons.add(button("leave lesson", Key.typed('l')));
        } else {
            buttons.add(button("lesson", Key.typed('l')));
        }
        buttons.add(button("panels", Key.typed('h')));
        buttons.add(button("open", Key.typed('o')));
        buttons.add(button("snap", Key.typed('p')));
        buttons.add(button("copy link", Key.typed(LINK)));
        return buttons;
    }

    private static List<Button> plot() {
        return List.of(button("recursive", Key.typed('r')), button("iterative", Key.typed('i')),
                button("n \u2212", Key.typed(',')), button("n +", Key.typed('.')),
                button("pyramid", Key.typed('v')), button("level \u2193", Key.coded(Key.DOWN)),
                button("level \u2191", Key.coded(Key.UP)), button("t* \u2190", Key.coded(Key.LEFT)),
                button("t* \u2192", Key.coded(Key.RIGHT)), button("hold t*", Key.typed('t')),
                button("explain", Key.typed('e')));
    }

    private static List<Button> curve() {
        return List.of(button("level \u2212", Key.typed('r')), button("level +", Key.typed('R')),
                button("t-values", Key.typed('u')), button("J-spline", Key.typed('j')),
                button("s \u2212", Key.typed('[')), button("s +", Key.typed(']')),
                button("global", Key.typed('g')), button("Catmull-Rom", Key.typed('c')),
                button("remove last", Key.typed(Key.BACKSPACE)), button("clear", Key.typed(' ')));
    }

    private static List<Button> animation() {
        return List.of(button("play / pause", Key.typed(' ')), button("global / local", Key.typed('g')),
                button("time \u2190", Key.coded(Key.LEFT)), button("time \u2192", Key.coded(Key.RIGHT)),
                button("grow", Key.typed('+')), button("shrink", Key.typed('-')),
                button("colour", Key.typed('c')), button("turn +15\u00B0", Key.typed('a')),
                button("turn \u221215\u00B0", Key.typed('A')), button("earlier", Key.typed('[')),
                button("later", Key.typed(']')), button("delete", Key.typed(Key.BACKSPACE)));
    }

    private static List<Button> samples() {
        return List.of(button("function", Key.typed('f')), button("nodes", Key.typed('c')),
                button("n \u2212", Key.typed(',')), button("n +", Key.typed('.')),
                button("recursive", Key.typed('r')), button("iterative", Key.typed('i')));
    }

    private static Button button(String label, Key key) {
        return new Button(label, key);
    }
}
