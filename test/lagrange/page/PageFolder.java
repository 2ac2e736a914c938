package lagrange.page;

import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Comparator;
import java.util.stream.Stream;
import javax.imageio.ImageIO;

/**
 * A scratch project folder for the page's tests: data/ (author.json, pic.jpg, explanation.md),
 * pictures/ with snapshots made here (real JPEGs and JSONs), and a small src/. Deleted by close.
 */
final class PageFolder implements AutoCloseable {

    /** The hostile name of the issue: it must show as written and make no element. */
    static final String HOSTILE_NAME = "<b>Eve & \"Mallory\"</b>";
    static final String EMAIL = "eve.mallory@example.org";

    final Path working;
    final Path data;
    final Path pictures;

    PageFolder() throws IOException {
        working = Files.createTempDirectory("lagrange-page-");
        data = Files.createDirectories(working.resolve("data"));
        pictures = Files.createDirectories(working.resolve("pictures"));
        Files.createDirectories(working.resolve("src/lagrange/page"));
        Files.writeString(working.resolve("src/lagrange/page/ProjectPage.java"), "class ProjectPage {}\n");
        Files.writeString(working.resolve("src/lagrange/Neville.java"), "class Neville {}\n");
    }

    /** A folder with the author (hostile name, an email), a face and the explanation. */
    static PageFolder withAuthor() throws IOException {
        PageFolder folder = new PageFolder();
        folder.author("{\"title\": \"Projects for CS3451 Fall 2011\", \"name\": " + quoted(HOSTILE_NAME)
                + ", \"email\": \"" + EMAIL + "\"}");
        jpeg(folder.data.resolve("pic.jpg"), 90, 120, Color.ORANGE, Color.ORANGE, Color.GRAY, Color.GRAY);
        Files.writeString(folder.data.resolve("explanation.md"), "# Blend\n\nLerp, then **lerp** the lerps.\n");
        return folder;
    }

    void author(String json) throws IOException {
        Files.writeString(data.resolve("author.json"), json, StandardCharsets.UTF_8);
    }

    /** pictures/Pnnn.jpg, 4 quadrants of these colours, and Pnnn.json holding {@code json} (none if null). */
    void snapshot(String name, String json, Color... quadrants) throws IOException {
        jpeg(pictures.resolve(name + ".jpg"), 300, 200, quadrants);
        if (json != null) {
            Files.writeString(pictures.resolve(name + ".json"), json, StandardCharsets.UTF_8);
        }
    }

    ProjectPage.Result write() {
        return ProjectPage.write(data.toFile(), pictures.toFile(), null, working.toFile());
    }

    String html() throws IOException {
        return Files.readString(pictures.resolve("index.html"), StandardCharsets.UTF_8);
    }

    /** A JPEG of width x height in four quadrants: top left, top right, bottom left, bottom right. */
    static void jpeg(Path file, int width, int height, Color... quadrants) throws IOException {
        BufferedImage image = new BufferedImage(width, height, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = image.createGraphics();
        for (int q = 0; q < 4; q++) {
            g.setColor(quadrants[q]);
            g.fillRect(q % 2 * width / 2, q / 2 * height / 2, width - width / 2, height - height / 2);
        }
        g.dispose();
        if (!ImageIO.write(image, "jpg", file.toFile())) {
            throw new IOException("no JPEG writer");
        }
    }

    static String quoted(String text) {
        return "\"" + text.replace("\\", "\\\\").replace("\"", "\\\"") + "\"";
    }

    static String plot(int n, String method) {
        return "{\"format\": 1, \"mode\": \"function plot\", \"constraints\": [{\"t\": 10, \"y\": 500},"
                + " {\"t\": 100, \"y\": 300}, {\"t\": 200, \"y\": 200}, {\"t\": 400, \"y\": 400}, {\"t\": 590, \"y\": 300}],"
                + " \"n\": " + n + ", \"method\": \"" + method + "\"}";
    }

    @Override
    public void close() {
        try (Stream<Path> files = Files.walk(working)) {
            for (Path p : files.sorted(Comparator.reverseOrder()).toList()) {
                Files.delete(p);
            }
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }
}
