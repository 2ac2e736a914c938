package lagrange.view;

import java.io.File;
import java.util.List;
import lagrange.lesson.Lesson;
import processing.awt.PGraphicsJava2D;

/** The frames of every mode and lesson page at two window sizes, and (main) writes them as pictures: test data. */
public final class DesktopPictures {

    /** The folder of the pictures made before the views moved, and the sizes they were made at. */
    static final File BEFORE = new File("test/data/desktop-before");
    static final int[][] SIZES = {{600, 600}, {1920, 1080}};

    public static void main(String[] args) {
        File out = new File(args[0]);
        out.mkdirs();
        frames((name, g) -> g.save(new File(out, name + ".png").getAbsolutePath()));
    }

    /** Each scene at each size, drawn as the window draws it, named as its picture is: "lesson-05-1920x1080". */
    static void frames(java.util.function.BiConsumer<String, PGraphicsJava2D> each) {
        for (int[] size : SIZES) {
            scenes((name, content) -> {
                PGraphicsJava2D g = new PGraphicsJava2D();
                g.setParent(Offscreen.APPLET);
                g.setPrimary(false);
                g.smooth(4);
                g.setSize(size[0], size[1]);
                Frame frame = new Frame(Offscreen.HEADER, Offscreen.FONTS);
                g.beginDraw();
                frame.draw(Offscreen.on(g), frame.layout(Offscreen.on(g), content), content);
                g.endDraw();
                each.accept(name + "-" + size[0] + "x" + size[1], g);
            });
        }
    }

    /** Every example, the pyramid and each explanation, three curves, every lesson page revealed. */
    static void scenes(java.util.function.BiConsumer<String, Frame.Content> scenes) {
        File[] examples = new File("data/examples").listFiles((d, n) -> n.endsWith(".json"));
        java.util.Arrays.sort(examples);
        for (File example : examples) {
            OpenerTest fresh = new OpenerTest();
            Opener.Opened opened = new Opener(new File("target/none"), new File("target/none"), fresh.views).open(example);
            scenes.accept("example-" + example.getName().replace(".json", ""), new Frame.Content(fresh.views.get(opened.view()), opened.view(), 4, "", List.of()));
        }
        for (int explanation = 0; explanation < 5; explanation++) {
            OpenerTest fresh = new OpenerTest();
            fresh.plot.key('v', 0, 0);
            fresh.plot.hover(300, 300);
            for (int e = 0; e < explanation; e++) {
                fresh.plot.key('e', 0, 0);
            }
            scenes.accept("pyramid-explanation-" + explanation, new Frame.Content(fresh.views.get(0), 0, 4, "", List.of()));
        }
        OpenerTest curves = new OpenerTest();
        new Opener(new File("target/none"), new File("target/none"), curves.views)
                .open(new File("data/examples/7-curve-uniform-loop.json"));
        for (char key : new char[] {'j', 'g', 'c'}) {
            curves.curve.key(key, 0, 0);
        }
        scenes.accept("three-curves", new Frame.Content(curves.views.get(1), 1, 4, "", List.of()));
        OpenerTest fresh = new OpenerTest();
        Opener opener = new Opener(new File("target/none"), new File("target/none"), fresh.views);
        Presenter presenter = new Presenter(Offscreen.FONTS);
        Opener.Opened opened = presenter.start(Lesson.pagesIn(new File("data", "lesson")), "lesson", opener);
        for (int page = 1; opened.view() >= 0; page++) {
            presenter.toggleReveal();
            View view = fresh.views.get(opened.view());
            scenes.accept(String.format("lesson-%02d", page), new Frame.Content(view, opened.view(), 4, "", List.of(presenter.panel(view.mode())), presenter.line()));
            opened = presenter.step(1, opener);
        }
    }
}
