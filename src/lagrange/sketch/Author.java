package lagrange.sketch;

import lagrange.files.Json;
import java.io.File;
import java.util.Map;
import lagrange.files.DataFiles;
import lagrange.files.ReadProblem;
import processing.core.PApplet;
import processing.core.PImage;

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

    /**
     * Reads author.json and pic.jpg from {@code data}, each the built-in one when {@code data}
     * has none (file by file), author.json as every file is read ({@link JsonTree#read}).
     */
    Author(File data, PApplet applet, int boxWidth, int boxHeight) {
        File authorFile = DataFiles.file(data, AUTHOR_FILE);
        Map<?, ?> author = Map.of();
        String problem = "";
        if (authorFile.isFile()) {
            try {
                author = texts(Json.read(authorFile), "title", "name", "email");
            } catch (ReadProblem unreadable) {
                problem = "data/" + AUTHOR_FILE + " could not be read: "
                        + shortened((unreadable.field().isEmpty() ? "it " : "") + unreadable.getMessage());
                System.err.println(problem);
            }
        }
        authorProblem = problem;
        title = shown(author, "title", DEFAULT_TITLE);
        name = shown(author, "name", "put your name in data/" + AUTHOR_FILE);
        email = shown(author, "email", "");
        File pictureFile = DataFiles.file(data, PICTURE_FILE);
        PImage image = pictureFile.isFile() ? applet.loadImage(pictureFile.getAbsolutePath()) : null;
        picture = image != null && image.width > 0 ? cropped(image, boxWidth, boxHeight) : null;
        pictureProblem = picture != null ? ""
                : pictureFile.isFile() ? "data/\npic.jpg\nis not an\nimage" : "no picture:\nput one\nin data/\npic.jpg";
    }

    /**
     * The file's object, after checking that each of {@code fields} present is a text.
     *
     * @throws ReadProblem naming the first field that is not, or "" if the file is no object
     */
    static Map<?, ?> texts(Object tree, String... fields) throws ReadProblem {
        if (!(tree instanceof Map<?, ?> object)) {
            throw new ReadProblem("", "is not a JSON object {...}");
        }
        for (String field : fields) {
            Object value = object.get(field);
            if (value != null && !(value instanceof String)) {
                throw new ReadProblem(field, "must be text in quotes, not " + Json.kind(value));
            }
        }
        return object;
    }

    /** The field's text, or {@code fallback} when it is absent or null, on one line and cut once. */
    private static String shown(Map<?, ?> author, String field, String fallback) {
        Object value = author.get(field);
        return value == null ? fallback : Opener.shortened((String) value);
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
