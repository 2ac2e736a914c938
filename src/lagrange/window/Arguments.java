package lagrange.window;

import java.util.List;
import java.util.Optional;

/**
 * What the sketch was asked for on its command line, after its class name: a window of a given
 * size ({@code --size=1280x720}) or the full screen ({@code --present}, on {@code --display=N}),
 * a lesson to present ({@code --lesson}, or {@code --lesson=FOLDER}), the project page to write
 * without a window ({@code --page}), and at most one file to open. Anything else is refused by
 * name, so that a typing slip never starts a sketch that silently ignores it.
 */
public record Arguments(int width, int height, boolean present, int display, Optional<String> lesson,
        boolean page, Optional<String> file) {

    /** The window's size when none is asked for: the stage at one pixel per unit. */
    public static final int DEFAULT_SIZE = 600;
    /** The smallest window side asked for by --size: below it no line of text fits. */
    public static final int SMALLEST = 200;
    /** The largest, far beyond any screen, so that a slip of the finger does not ask for gigabytes. */
    public static final int LARGEST = 10_000;
    /** The lesson --lesson alone opens: the lecture's, shipped in data/. */
    public static final String LECTURE_LESSON = "lesson";
    /** The refusal of an empty argument (a shell's {@code ""}), which names no file. */
    static final String EMPTY = "an empty argument (\"\"): give the name of a file to open, or an option";

    /**
     * @throws IllegalArgumentException naming the argument that is not one of these, a size that is
     *     not two whole numbers from {@link #SMALLEST} to {@link #LARGEST}, a display that is not a
     *     whole number from 1, --size with --present, a second file, or an empty argument
     */
    public static Arguments parse(List<String> arguments) {
        int width = DEFAULT_SIZE;
        int height = DEFAULT_SIZE;
        boolean sized = false;
        boolean present = false;
        int display = 0;
        Optional<String> lesson = Optional.empty();
        boolean page = false;
        Optional<String> file = Optional.empty();
        for (String argument : arguments) {
            if (argument.isEmpty()) {
                // found by ArgumentsFuzzTest: two were taken as two files, and the refusal named neither
                throw new IllegalArgumentException(EMPTY);
            } else if (argument.startsWith("--size=")) {
                int[] size = size(argument.substring("--size=".length()), argument);
                width = size[0];
                height = size[1];
                sized = true;
            } else if (argument.equals("--present")) {
                present = true;
            } else if (argument.startsWith("--display=")) {
                display = whole(argument.substring("--display=".length()), argument, 1, 64);
            } else if (argument.equals("--lesson")) {
                lesson = Optional.of(LECTURE_LESSON);
            } else if (argument.startsWith("--lesson=") && argument.length() > "--lesson=".length()) {
                lesson = Optional.of(argument.substring("--lesson=".length()));
            } else if (argument.equals("--page")) {
                page = true;
            } else if (argument.startsWith("--")) {
                throw new IllegalArgumentException("unknown option " + argument
                        + ": the options are --size=WxH, --present, --display=N, --lesson[=FOLDER] and --page");
            } else if (file.isPresent()) {
                throw new IllegalArgumentException("one file at a time: " + file.get() + " and " + argument);
            } else {
                file = Optional.of(argument);
            }
        }
        if (sized && present) {
            throw new IllegalArgumentException("--size and --present ask for two windows: give one of them");
        }
        return new Arguments(width, height, present, display, lesson, page, file);
    }

    /** "1280x720" as {1280, 720}. */
    private static int[] size(String text, String argument) {
        String[] sides = text.split("x", -1);
        if (sides.length != 2) {
            throw new IllegalArgumentException(argument + ": the size is written WIDTHxHEIGHT, as --size=1280x720");
        }
        return new int[] {whole(sides[0], argument, SMALLEST, LARGEST), whole(sides[1], argument, SMALLEST, LARGEST)};
    }

    private static int whole(String text, String argument, int least, int most) {
        int value;
        try {
            value = Integer.parseInt(text);
        } catch (NumberFormatException notWhole) {
            throw new IllegalArgumentException(argument + ": \"" + text + "\" is not a whole number");
        }
        if (value < least || value > most) {
            throw new IllegalArgumentException(argument + ": " + value + " is not from " + least + " to " + most);
        }
        return value;
    }
}
