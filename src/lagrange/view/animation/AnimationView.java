package lagrange.view.animation;

import java.util.ArrayList;
import java.util.List;
import lagrange.animation.AnimationModel;
import lagrange.animation.AnimationStatus;
import lagrange.animation.Keyframe;
import lagrange.animation.PathSamples;
import lagrange.animation.Timeline;
import lagrange.draw.Canvas;
import lagrange.files.JsonObject;
import lagrange.files.SnapshotReader;
import lagrange.mode.Area;
import lagrange.mode.Mode;
import lagrange.view.Fonts;
import lagrange.view.Header;
import lagrange.view.NumberedDisk;
import lagrange.view.Panel;
import lagrange.view.View;
import lagrange.window.Layout;

/**
 * Draws the animation: the faint path, each keyframe as a pale disk in its own size, colour and
 * orientation, the animated disk at the current time, every keyframe's number over all of them,
 * and the timeline ({@link TimelineView}) on a band of its own; beside it, the keyframes' table.
 */
public final class AnimationView implements View {

    static final int PATH_COLOUR = 0xFFC8C8D8;
    static final int SELECTED_COLOUR = NumberedDisk.SELECTED_COLOUR;
    public static final int NOW_COLOUR = TimelineView.NOW_COLOUR;
    public static final int TIMELINE_FROM_BOTTOM = (int) Timeline.FROM_BOTTOM;
    /** How opaque a keyframe's disk is, so that the animated disk stands out over them. */
    private static final int KEYFRAME_ALPHA = 90;
    /** The orientation mark starts this far from the centre, clear of the number written there. */
    static final float NUMBER_CLEARANCE = 10;
    /** The shortest orientation mark, outside the disk if the disk is smaller. */
    private static final float SHORTEST_MARK = 6;
    /** A keyframe's centre stays this far from the free area's edges and the timeline's band. */
    private static final double KEYFRAME_MARGIN = 25;

    private final AnimationModel animation;
    private final Fonts fonts;
    private final int width;
    private final int height;

    /** The animation drawn in a window of width x height pixels. */
    public AnimationView(AnimationModel animation, Fonts fonts, int width, int height) {
        this.animation = animation;
        this.fonts = fonts;
        this.width = width;
        this.height = height;
    }

    /** The model as the window lays it out: keyframes inside the header's free area and above the timeline's band. */
    public static AnimationModel model(int width, int height) {
        Area free = Header.freeArea(width, height, KEYFRAME_MARGIN);
        Timeline timeline = Timeline.atBottom(width, height);
        Area keyframes = new Area(free.left(), free.top(), free.right(),
                timeline.y() - TimelineView.BAND_ABOVE - KEYFRAME_MARGIN);
        return new AnimationModel(keyframes, timeline);
    }

    @Override
    public Mode mode() {
        return animation;
    }

    @Override
    public void draw(Canvas g) {
        // the path and the disks stay in the drawing area: a polynomial that overshoots must not
        // run under the header, the messages or the timeline's numbers
        float top = Header.TOP_BAND;
        float bottom = (float) animation.timeline().y() - TimelineView.BAND_ABOVE;
        g.clip(0, top, Layout.STAGE, bottom - top);
        drawPath(g, animation.path());
        List<Keyframe> keyframes = animation.keyframes();
        for (int i = 0; i < keyframes.size(); i++) {
            Keyframe k = keyframes.get(i);
            if (i == animation.selected()) {
                NumberedDisk.ring(g, k.x(), k.y(), 2 * k.radius());
            }
            disk(g, k, KEYFRAME_ALPHA, 1);
        }
        animation.pose().ifPresent(pose -> disk(g, pose, 255, 2.5f));
        Header.clipToDrawingArea(g); // the frame's clip, for the numbers and the timeline
        // the numbers last, each on a halo, so that neither the animated disk nor a dark fill hides one
        g.textFont(fonts.text);
        for (int i = 0; i < keyframes.size(); i++) {
            NumberedDisk.label(g, Integer.toString(i), keyframes.get(i).x(), keyframes.get(i).y());
        }
        new TimelineView(animation, fonts).draw(g);
    }

    private static void drawPath(Canvas g, PathSamples path) {
        g.noFill();
        g.stroke(PATH_COLOUR);
        g.strokeWeight(2);
        g.beginShape();
        for (int i = 0; i < path.size(); i++) {
            g.vertex((float) path.x(i), (float) path.y(i));
        }
        g.endShape();
    }

    /** A disk of the keyframe's radius and colour, with a mark along its angle that leaves the centre to the number. */
    private static void disk(Canvas g, Keyframe k, int alpha, float weight) {
        float x = (float) k.x();
        float y = (float) k.y();
        float r = (float) k.radius();
        g.stroke(0);
        g.strokeWeight(weight);
        g.fill((float) k.red(), (float) k.green(), (float) k.blue(), alpha);
        g.ellipse(x, y, 2 * r, 2 * r);
        float cos = (float) Math.cos(k.angle());
        float sin = (float) Math.sin(k.angle());
        float end = Math.max(r, NUMBER_CLEARANCE + SHORTEST_MARK);
        g.line(x + NUMBER_CLEARANCE * cos, y + NUMBER_CLEARANCE * sin, x + end * cos, y + end * sin);
    }

    /** Beside the stage, the keyframes' table ({@link KeyframesPanel}); below it, nothing: the stage keeps its height. */
    @Override
    public List<Panel> panels(boolean beside) {
        return beside ? List.of(new KeyframesPanel(animation, fonts)) : List.of();
    }

    @Override
    public String status() {
        return AnimationStatus.of(animation, Area.window(width, height));
    }

    /** The keyframes as the window shows them: angles in degrees; "selected" only when one is. */
    @Override
    public JsonObject snapshot() {
        List<Object> keyframes = new ArrayList<>();
        for (Keyframe k : animation.keyframes()) {
            keyframes.add(new JsonObject()
                    .put("time", k.time())
                    .put("x", k.x())
                    .put("y", k.y())
                    .put("radius", k.radius())
                    .put("red", k.red())
                    .put("green", k.green())
                    .put("blue", k.blue())
                    .put("angleRadians", k.angle()));
        }
        JsonObject json = new JsonObject()
                .put("format", SnapshotReader.FORMAT)
                .put("mode", animation.name())
                .put("scheme", animation.scheme().label())
                .put("time", animation.time())
                .put("playing", animation.isPlaying())
                .put("keyframes", keyframes);
        return animation.selected() >= 0 ? json.put("selected", animation.selected()) : json;
    }
}
