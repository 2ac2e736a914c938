package lagrange.sketch;

import java.util.List;
import lagrange.files.SnapshotReader;
import lagrange.animation.AnimationModel;
import lagrange.animation.Keyframe;
import lagrange.animation.KeyframeBlend;
import lagrange.animation.PathSamples;
import lagrange.mode.Area;
import lagrange.mode.Mode;
import processing.core.PConstants;
import processing.core.PGraphics;
import processing.data.JSONArray;
import processing.data.JSONObject;

/**
 * Draws the animation: the faint path, each keyframe as a pale disk in its own size, colour and
 * orientation, the animated disk at the current time, and a timeline of the keyframes' times.
 */
final class AnimationView implements View {

    static final int PATH_COLOUR = 0xFFC8C8D8;
    static final int SELECTED_COLOUR = NumberedDisk.SELECTED_COLOUR;
    static final int NOW_COLOUR = 0xFFD02020;
    /** How opaque a keyframe's disk is, so that the animated disk stands out over them. */
    private static final int KEYFRAME_ALPHA = 90;
    static final int TIMELINE_MARGIN = 40;
    /** Above the message lines (two at most) and the help band. */
    static final int TIMELINE_FROM_BOTTOM = 112;
    /** Pixels between two tick numbers for both to be written; closer ones write only the first. */
    private static final float LABEL_GAP = 14;

    /** A keyframe's centre stays this far from the free area's edges and the timeline. */
    private static final double KEYFRAME_MARGIN = 25;

    private final AnimationModel animation;
    private final Fonts fonts;
    private final int width;
    private final int height;

    /** The animation drawn in a window of width x height pixels. */
    AnimationView(AnimationModel animation, Fonts fonts, int width, int height) {
        this.animation = animation;
        this.fonts = fonts;
        this.width = width;
        this.height = height;
    }

    /** Where keyframes' centres stay: inside the header's free area and above the timeline. */
    static Area keyframeArea(int width, int height) {
        Area free = Header.freeArea(width, height, KEYFRAME_MARGIN);
        return new Area(free.left(), free.top(), free.right(), height - TIMELINE_FROM_BOTTOM - KEYFRAME_MARGIN - 8);
    }

    @Override
    public Mode mode() {
        return animation;
    }

    @Override
    public void draw(PGraphics g) {
        drawPath(g, animation.path());
        List<Keyframe> keyframes = animation.keyframes();
        g.textFont(fonts.text);
        g.textAlign(PConstants.CENTER, PConstants.CENTER);
        for (int i = 0; i < keyframes.size(); i++) {
            Keyframe k = keyframes.get(i);
            if (i == animation.selected()) {
                NumberedDisk.ring(g, k.x(), k.y(), 2 * k.radius());
            }
            disk(g, k, KEYFRAME_ALPHA, 1);
        }
        animation.pose().ifPresent(pose -> disk(g, pose, 255, 2.5f));
        // the numbers last, so that the animated disk hides none
        g.fill(0);
        for (int i = 0; i < keyframes.size(); i++) {
            g.text(i, (float) keyframes.get(i).x(), (float) keyframes.get(i).y() - 1);
        }
        drawTimeline(g, keyframes);
    }

    private static void drawPath(PGraphics g, PathSamples path) {
        g.noFill();
        g.stroke(PATH_COLOUR);
        g.strokeWeight(2);
        g.beginShape();
        for (int i = 0; i < path.size(); i++) {
            g.vertex((float) path.x(i), (float) path.y(i));
        }
        g.endShape();
    }

    /** A disk of the keyframe's radius and colour, with a mark from its centre along its angle. */
    private static void disk(PGraphics g, Keyframe k, int alpha, float weight) {
        float x = (float) k.x();
        float y = (float) k.y();
        float r = (float) k.radius();
        g.stroke(0);
        g.strokeWeight(weight);
        g.fill((float) k.red(), (float) k.green(), (float) k.blue(), alpha);
        g.ellipse(x, y, 2 * r, 2 * r);
        g.line(x, y, x + r * (float) Math.cos(k.angle()), y + r * (float) Math.sin(k.angle()));
    }

    private void drawTimeline(PGraphics g, List<Keyframe> keyframes) {
        if (keyframes.isEmpty()) {
            return;
        }
        float y = g.height - TIMELINE_FROM_BOTTOM;
        // on a light band of its own, so that no disk or path behind it hides a number
        g.noStroke();
        g.fill(255, 210);
        g.rect(0, y - 24, g.width, 52);
        g.stroke(0);
        g.strokeWeight(1);
        g.line(TIMELINE_MARGIN, y, g.width - TIMELINE_MARGIN, y);
        g.textFont(fonts.text);
        g.fill(0);
        g.textAlign(PConstants.RIGHT, PConstants.CENTER);
        g.text(String.format(java.util.Locale.ROOT, "%.1f s", animation.firstTime()), TIMELINE_MARGIN - 6, y);
        g.textAlign(PConstants.LEFT, PConstants.CENTER);
        g.text(String.format(java.util.Locale.ROOT, "%.1f s", animation.lastTime()), g.width - TIMELINE_MARGIN + 6, y);
        // keyframe numbers above their ticks, as on the disks; the current time below the line
        g.textAlign(PConstants.CENTER, PConstants.BOTTOM);
        float lastLabel = Float.NEGATIVE_INFINITY;
        for (int i = 0; i < keyframes.size(); i++) {
            float x = timelineX(g, keyframes.get(i).time());
            g.stroke(i == animation.selected() ? SELECTED_COLOUR : 0);
            g.strokeWeight(i == animation.selected() ? 3 : 1.5f);
            g.line(x, y - 6, x, y + 6);
            if (x - lastLabel >= LABEL_GAP) {
                g.fill(0);
                g.text(i, x, y - 7);
                lastLabel = x;
            }
        }
        float now = timelineX(g, animation.time());
        g.stroke(NOW_COLOUR);
        g.strokeWeight(3);
        g.line(now, y - 4, now, y + 12);
        g.fill(NOW_COLOUR);
        g.textAlign(PConstants.CENTER, PConstants.TOP);
        g.text(seconds(animation.time()), now, y + 13);
    }

    private float timelineX(PGraphics g, double t) {
        return timelineX(g.width, t, animation.firstTime(), animation.lastTime());
    }

    /** Where time t stands on the timeline, which spans the first keyframe's time to the last's. */
    static float timelineX(int width, double t, double first, double last) {
        double span = last - first;
        double fraction = span > 0 ? (t - first) / span : 0.5;
        return (float) (TIMELINE_MARGIN + fraction * (width - 2 * TIMELINE_MARGIN));
    }

    private static String seconds(double t) {
        return String.format(java.util.Locale.ROOT, "%.2f s", t);
    }

    @Override
    public String status() {
        int count = animation.keyframes().size();
        if (count == 0) {
            return "no keyframes yet   scheme: " + animation.scheme().label();
        }
        int used = animation.blend().support(animation.time()).size();
        String scheme = animation.scheme() == KeyframeBlend.Scheme.GLOBAL
                ? "global: the polynomial through all " + count + (count == 1 ? " keyframe" : " keyframes")
                : "local: the polynomial through the " + used + (used == 1 ? " keyframe" : " keyframes") + " around t";
        String offWindow = animation.pose().map(p -> p.x() < 0 || p.x() >= width || p.y() < 0 || p.y() >= height)
                .orElse(false) ? "   (the disk is off the window)" : "";
        return scheme + "   t = " + seconds(animation.time()) + "   " + (animation.isPlaying() ? "playing" : "paused")
                + offWindow;
    }

    @Override
    public JSONObject snapshot() {
        JSONArray keyframes = new JSONArray();
        for (Keyframe k : animation.keyframes()) {
            keyframes.append(new JSONObject()
                    .setDouble("time", k.time())
                    .setDouble("x", k.x())
                    .setDouble("y", k.y())
                    .setDouble("radius", k.radius())
                    .setDouble("red", k.red())
                    .setDouble("green", k.green())
                    .setDouble("blue", k.blue())
                    .setDouble("angleRadians", k.angle()));
        }
        return new JSONObject()
                .setInt("format", SnapshotReader.FORMAT)
                .setString("mode", animation.name())
                .setString("scheme", animation.scheme().label())
                .setDouble("time", animation.time())
                .setBoolean("playing", animation.isPlaying())
                .setInt("selected", animation.selected())
                .setJSONArray("keyframes", keyframes);
    }
}
