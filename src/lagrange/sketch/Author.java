package lagrange.sketch;

import java.io.File;
import processing.core.PApplet;
import processing.core.PImage;
import processing.data.JSONObject;

/**
 * Who made the sketch, read from data/ so that a user makes it theirs without touching code: the
 * title and name in author.json, the picture in pic.jpg. Either file may be missing or broken;
 * then {@link #authorProblem} or {@link #pictureProblem} says so, in the window and on the console.
 */
final class Author {

    static final String AUTHOR_FILE = "author.json";
    static final String PICTURE_FILE = "pic.jpg";
    static final String DEFAULT_TITLE = "Lagrange interpolation with Neville's algorithm";
    /** The parser's message is cut to this many characters: its first line says what is wrong. */
    private static final int PROBLEM_LENGTH = 80;

    final String title;
    final String name;
    /** The optional "email" of author.json (the project page shows it), "" when absent. */
    final String email;
    /** Why author.json could not be read, shown in place of the name; "" when it was read or is absent. */
    final String authorProblem;
    /** The picture cropped to the box's shape, or null. */
    final PImage picture;
    /** Why there is no picture, shown in its place; "" when there is one. */
    final String pictureProblem;

    /** Reads author.json and pic.jpg from {@code data}, with the applet's loaders. */
    Author(File data, PApplet applet, int boxWidth, int boxHeight) {
        File authorFile = new File(data, AUTHOR_FILE);
        JSONObject author = new JSONObject();
        String problem = "";
        if (authorFile.isFile()) {
            try {
                JSONObject json = applet.loadJSONObject(authorFile);
                author = json != null ? json : author;
            } catch (RuntimeException unreadable) {
                problem = "data/" + AUTHOR_FILE + " could not be read: " + shortened(unreadable.getMessage());
                System.err.println(problem);
            }
        }
        authorProblem = problem;
        title = author.getString("title", DEFAULT_TITLE);
        name = author.getString("name", "put your name in data/" + AUTHOR_FILE);
        email = author.getString("email", "");
        File pictureFile = new File(data, PICTURE_FILE);
        PImage image = pictureFile.isFile() ? applet.loadImage(pictureFile.getAbsolutePath()) : null;
        picture = image != null && image.width > 0 ? cropped(image, boxWidth, boxHeight) : null;
        pictureProblem = picture != null ? ""
                : pictureFile.isFile() ? "data/\npic.jpg\nis not an\nimage" : "no picture:\nput one\nin data/\npic.jpg";
    }

    private static String shortened(String message) {
        String firstLine = message == null ? "no reason given" : message.strip().lines().findFirst().orElse("");
        return firstLine.length() <= PROBLEM_LENGTH ? firstLine
                : firstLine.substring(0, PROBLEM_LENGTH - 1) + TextFit.ELLIPSIS;
    }

    /** The image's centred part of the box's shape, so that drawing it in the box stretches nothing. */
    private static PImage cropped(PImage image, int boxWidth, int boxHeight) {
        int[] crop = centredCrop(image.width, image.height, boxWidth, boxHeight);
        return image.get(crop[0], crop[1], crop[2], crop[3]);
    }

    /**
     * The largest rectangle of a box's shape centred in a width x height image, as {x, y, w, h}:
     * the full height and a middle strip of a wide image, the full width of a tall one.
     */
    static int[] centredCrop(int width, int height, int boxWidth, int boxHeight) {
        // compare the shapes in whole numbers: width / height against boxWidth / boxHeight
        if ((long) width * boxHeight > (long) height * boxWidth) {
            int w = Math.max(1, (int) Math.round((double) height * boxWidth / boxHeight));
            return new int[] {(width - w) / 2, 0, w, height};
        }
        int h = Math.max(1, (int) Math.round((double) width * boxHeight / boxWidth));
        return new int[] {0, (height - h) / 2, width, h};
    }
}
