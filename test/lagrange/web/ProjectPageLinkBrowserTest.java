package lagrange.web;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Comparator;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;
import javax.imageio.ImageIO;
import lagrange.page.AppletCopy;
import lagrange.page.ProjectPage;
import org.junit.jupiter.api.Test;

/**
 * The project page written by --page, in a folder with the web build: its "Run it in your
 * browser" opens the copy beside it, with the page's own author, and a snapshot's "open it live"
 * opens that snapshot's state there.
 */
class ProjectPageLinkBrowserTest {

    @Test
    void runItInYourBrowserOpensTheCopyAndOpenItLiveTheSnapshot() throws IOException {
        WebPage.require();
        Path working = Files.createTempDirectory("lagrange-page-link-");
        try (WebPage page = WebPage.start(1280, 800, 1)) {
            AppletCopy.copyTree(WebPage.BUILD, working.resolve("target/web"));
            Path data = Files.createDirectories(working.resolve("data"));
            Files.writeString(data.resolve("author.json"), "{\"title\": \"Ann's applet\", \"name\": \"Ann LEE\"}");
            Path pictures = Files.createDirectories(working.resolve("pictures"));
            ImageIO.write(new BufferedImage(60, 60, BufferedImage.TYPE_INT_RGB), "jpg", pictures.resolve("P000.jpg").toFile());
            Files.copy(Path.of("data/examples/4-practice-3-cubic-smoothing.json"), pictures.resolve("P000.json"));
            ProjectPage.Result written = ProjectPage.write(working.toFile());
            assertTrue(written.written(), written.message());
            String html = Files.readString(pictures.resolve("index.html"), StandardCharsets.UTF_8);

            page.driver.get(pictures.resolve("index.html").toUri().toString());
            page.driver.findElement(org.openqa.selenium.By.linkText("Run it in your browser")).click();
            page.waitUntil("the sketch's first frame", () -> page.frames() >= 1);
            assertEquals("Ann's applet", page.driver.getTitle(), "the page's own author");
            assertTrue(page.status().startsWith("function plot"), page.status());

            Matcher live = Pattern.compile("href=\"(applet/index.html#[^\"]+)\">open it live").matcher(html);
            assertTrue(live.find(), "the snapshot's live link");
            page.driver.get(pictures.resolve("index.html").toUri().toString());
            page.driver.findElement(org.openqa.selenium.By.linkText("open it live")).click();
            page.waitUntil("the sketch's first frame", () -> page.frames() >= 1);
            assertTrue(page.message().startsWith("opened the link: Practice problem 3"), page.message());
            assertTrue(page.status().startsWith("function plot: method: recursive   n = 4 points"), page.status());
        } finally {
            try (Stream<Path> tree = Files.walk(working)) {
                for (Path p : tree.sorted(Comparator.reverseOrder()).toList()) {
                    Files.delete(p);
                }
            }
        }
    }
}
