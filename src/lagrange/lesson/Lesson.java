package lagrange.lesson;

import java.io.File;
import java.util.Arrays;
import java.util.List;

/**
 * A lesson: a folder of pages, each a snapshot file with a caption, shown one at a time in
 * file-name order. It knows which page is on and whether its answer is revealed; opening the
 * page's file is the window's work, done again at each step, so that stepping back returns to
 * the page as it was written, whatever the user did on it.
 */
public final class Lesson {

    private final List<File> pages;
    private int page;
    private boolean revealed;

    /** A lesson of these pages, in this order, on the first. @throws IllegalArgumentException if there are none */
    public Lesson(List<File> pages) {
        if (pages.isEmpty()) {
            throw new IllegalArgumentException("a lesson needs at least one page");
        }
        this.pages = List.copyOf(pages);
    }

    /** The JSON files of a folder, by name: a lesson's pages. Empty when it has none or is no folder. */
    public static List<File> pagesIn(File folder) {
        File[] found = folder.listFiles((dir, name) -> name.endsWith(".json"));
        return found == null ? List.of() : Arrays.stream(found).filter(File::isFile).sorted().toList();
    }

    /** The page on, counted from 1 as the header says it. */
    public int page() {
        return page + 1;
    }

    public int pages() {
        return pages.size();
    }

    /** The file of the page on. */
    public File file() {
        return pages.get(page);
    }

    /** Whether the page's answer is shown. */
    public boolean revealed() {
        return revealed;
    }

    /** ENTER: shows the answer, or hides it again. */
    public void toggleReveal() {
        revealed = !revealed;
    }

    /**
     * One page forward (+1) or back (-1); the answer of the page arrived at is hidden. Returns
     * false, staying, at either end.
     */
    public boolean step(int direction) {
        int wanted = page + Integer.signum(direction);
        if (direction == 0 || wanted < 0 || wanted >= pages.size()) {
            return false;
        }
        page = wanted;
        revealed = false;
        return true;
    }
}
