package lagrange.view;

import lagrange.files.Json;
import java.io.File;
import java.util.Map;
import lagrange.files.DataFiles;
import lagrange.files.ReadProblem;
import java.io.IOException;
import java.nio.file.Files;
import lagrange.draw.Picture;

/**
 * Who made the sketch, read from data/ so that a user makes it theirs without touching code: the
 * title and name in author.json, the picture in pic.jpg. Either file may be missing or broken;
 * then {@link #authorProblem} or {@link #pictureProblem} says so, in the window and on the console.
 */
public final class Author {

    static final String AUTHOR_FILE = "author.json";
    static final String PICTURE_FILE = "pic.jpg";
    static final String DEFAULT_TITLE = "Lagrange interpolation with Neville's algorithm";

    final String title;
    final String name;
    /** The optional "email" of author.json (the project page shows it), "" when absent. */
    final String email;
    /** Why author.json could not be read, shown in place of the name; "" when it was read or is absent. */
    final String authorProblem;
    /** The picture, or null; the part of it {@link #crop} says is drawn into the box. */
    final Picture picture;
    /** The picture's centred part of the box's shape, {x, y, w, h} in its pixels, so that nothing is stretched. */
    final int[] crop;
    /** Why there is no picture, shown in its place; "" when there is one. */
    final String pictureProblem;

    /**
     * Reads author.json and pic.jpg from {@code data}, each the built-in one when {@code data}
     * has none (file by file), author.json as every file is read ({@link Json#read}).
     */
    public static Author read(File data, int boxWidth, int boxHeight) {
        File authorFile = DataFiles.file(data, AUTHOR_FILE);
        File pictureFile = DataFiles.file(data, PICTURE_FILE);
        byte[] picture = null;
        if (pictureFile.isFile()) {
            try {
                picture = Files.readAllBytes(pictureFile.toPath());
            } catch (IOException unreadable) {
                picture = new byte[0];
            }
        }
        try {
            return new Author(authorFile.isFile() ? Json.read(authorFile) : null, picture, boxWidth, boxHeight);
        } catch (ReadProblem unreadable) {
            return new Author(unreadable, picture, boxWidth, boxHeight);
        }
    }

    /**
     * The author of a page or a link, from author.json's text (null when there is none) and
     * pic.jpg's bytes (null when there is none), on any surface.
     */
    public static Author of(String authorJson, byte[] picture, int boxWidth, int boxHeight) {
        try {
            return new Author(authorJson == null ? null : Json.parse(authorJson), picture, boxWidth, boxHeight);
        } catch (ReadProblem unreadable) {
            return new Author(unreadable, picture, boxWidth, boxHeight);
        }
    }

    /** {@code author} is the file's tree, null for none, or the ReadProblem it could not be read for. */
    private Author(Object author, byte[] pictureFile, int boxWidth, int boxHeight) {
        Map<?, ?> fields = Map.of();
        String problem = "";
        try {
            if (author instanceof ReadProblem unreadable) {
                throw unreadable;
            }
            fields = author == null ? Map.of() : texts(author, "title", "name", "email");
        } catch (ReadProblem unreadable) {
            problem = "data/" + AUTHOR_FILE + " could not be read: "
                    + firstLine((unreadable.field().isEmpty() ? "it " : "") + unreadable.getMessage());
            System.err.println(problem);
        }
        authorProblem = problem;
        title = shown(fields, "title", DEFAULT_TITLE);
        name = shown(fields, "name", "put your name in data/" + AUTHOR_FILE);
        email = shown(fields, "email", "");
        picture = Picture.of(pictureFile);
        crop = picture == null ? null : centredCrop(picture.width(), picture.height(), boxWidth, boxHeight);
        if (picture == null && pictureFile != null) {
            System.err.println("data/" + PICTURE_FILE + " is no picture (a JPEG, PNG or GIF): the box says so");
        }
        pictureProblem = picture != null ? ""
                : pictureFile != null ? "data/\npic.jpg\nis not an\nimage" : "no picture:\nput one\nin data/\npic.jpg";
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
        // a name is drawn whole on every picture, the LAST name too: one too long for that is refused, never cut
        if (object.get("name") instanceof String name && name.length() > Opener.MAX_MESSAGE) {
            throw new ReadProblem("name", "is " + name.length() + " characters long: at most " + Opener.MAX_MESSAGE
                    + " fit whole on a picture");
        }
        return object;
    }

    /** The field's text, or {@code fallback} when it is absent or null, on one line and cut once. */
    private static String shown(Map<?, ?> author, String field, String fallback) {
        Object value = author.get(field);
        return value == null ? fallback : Opener.shortened((String) value);
    }

    /** The message's first line, whole: a refusal names a field and a place, and is never cut (issue 27, item 11). */
    private static String firstLine(String message) {
        return message == null ? "no reason given" : message.strip().split("\\R", 2)[0];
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
