package lagrange.view.animation;

import java.util.List;
import java.util.Locale;
import lagrange.animation.AnimationModel;
import lagrange.animation.AnimationStatus;
import lagrange.animation.Keyframe;
import lagrange.animation.Timeline;
import lagrange.view.Fonts;
import lagrange.window.Layout;
import lagrange.draw.Canvas;

/**
 * The animation's timeline, where the model's {@link Timeline} lies: a tick per keyframe with its
 * number above (pushed apart, with a leader to its tick, where keyframes are close, so that every
 * number stays readable), the first and last times at the ends, and the current time in red
 * below. It lies on an opaque band of its own, so that no disk or path behind it hides a number.
 */
final class TimelineView {

    static final int NOW_COLOUR = 0xFFD02020;
    /** The band reaches this far above the line (the tick numbers) and below it (the current time). */
    static final int BAND_ABOVE = 28;
    static final int BAND_BELOW = 30;
    private static final int BAND_COLOUR = 0xFFF8F8F8;
    /** Pixels between the centres of two tick numbers: two digits' width and a space. */
    static final float LABEL_GAP = 14;
    /** Tick numbers stand this far above the line, leaving room for a leader to a tick they moved away from. */
    static final float LABEL_RISE = 12;
    private static final float TICK = 6;

    private final AnimationModel animation;
    private final Fonts fonts;

    TimelineView(AnimationModel animation, Fonts fonts) {
        this.animation = animation;
        this.fonts = fonts;
    }

    void draw(Canvas g) {
        List<Keyframe> keyframes = animation.keyframes();
        if (keyframes.isEmpty()) {
            return;
        }
        Timeline line = animation.timeline();
        float y = (float) line.y();
        g.noStroke();
        g.fill(BAND_COLOUR);
        g.rect(0, y - BAND_ABOVE, Layout.STAGE, BAND_ABOVE + BAND_BELOW);
        g.stroke(0);
        g.strokeWeight(1);
        g.line((float) line.left(), y, (float) line.right(), y);
        g.textFont(fonts.text);
        g.fill(0);
        g.textAlign(Canvas.RIGHT, Canvas.CENTER);
        g.text(String.format(Locale.ROOT, "%.1f s", animation.firstTime()), (float) line.left() - TICK, y);
        g.textAlign(Canvas.LEFT, Canvas.CENTER);
        g.text(String.format(Locale.ROOT, "%.1f s", animation.lastTime()), (float) line.right() + TICK, y);
        float[] ticks = new float[keyframes.size()];
        for (int i = 0; i < ticks.length; i++) {
            ticks[i] = x(keyframes.get(i).time());
        }
        float[] labels = spread(ticks, LABEL_GAP, (float) line.right());
        g.textAlign(Canvas.CENTER, Canvas.BOTTOM);
        for (int i = 0; i < ticks.length; i++) {
            boolean selected = i == animation.selected();
            g.stroke(selected ? AnimationView.SELECTED_COLOUR : 0);
            g.strokeWeight(selected ? 3 : 1.5f);
            g.line(ticks[i], y - TICK, ticks[i], y + TICK);
            g.strokeWeight(1);
            g.line(labels[i], y - LABEL_RISE, ticks[i], y - TICK);
            g.fill(selected ? AnimationView.SELECTED_COLOUR : 0xFF000000);
            g.text(String.valueOf(i), labels[i], y - LABEL_RISE);
        }
        float now = x(animation.time());
        g.stroke(NOW_COLOUR);
        g.strokeWeight(3);
        g.line(now, y - 4, now, y + 2 * TICK);
        g.fill(NOW_COLOUR);
        g.textAlign(Canvas.CENTER, Canvas.TOP);
        g.text(AnimationStatus.seconds(animation.time()), now, y + 2 * TICK + 1);
    }

    private float x(double t) {
        return (float) animation.timeline().x(t, animation.firstTime(), animation.lastTime());
    }

    /**
     * Where to write labels for increasing positions {@code at}: as near each as can be with
     * centres at least {@code gap} apart and none past {@code right}. A pass to the right pushes
     * crowded labels apart, a pass back pulls the last ones in from {@code right}.
     */
    static float[] spread(float[] at, float gap, float right) {
        float[] placed = at.clone();
        for (int i = 1; i < placed.length; i++) {
            placed[i] = Math.max(placed[i], placed[i - 1] + gap);
        }
        for (int i = placed.length - 1; i >= 0; i--) {
            float limit = i == placed.length - 1 ? Math.max(right, at[i]) : placed[i + 1] - gap;
            placed[i] = Math.min(placed[i], limit);
        }
        return placed;
    }
}
