package lagrange.page;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Color;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.net.URLDecoder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;

/**
 * The written page in a real browser (Debian's chromium, headless): a checking page beside it
 * loads it in two frames, a desktop's and a phone's, and writes into its own DOM what the
 * browser made of it (every image, loaded or not, and where; the name, the email and the
 * captions as text; the elements a hostile name could have made). A screenshot of the page
 * itself must then show the newest snapshot where the browser put it.
 */
class ProjectPageBrowserTest {

    private static final int WIDTH = 800;
    private static final int PHONE = 360;
    private static final int SCREEN_HEIGHT = 1200;
    /** JPEG's round-off on flat colours is a few levels; a wrong picture is off by 100 or more. */
    private static final int COLOUR_TOLERANCE = 40;
    private static final Color[] NEWEST = {Color.RED, Color.GREEN, Color.BLUE, Color.YELLOW};

    /**
     * The checking page: once it has loaded, which it does only after both frames have, with their
     * pictures (or their failures), it writes one line per finding.
     */
    private static final String CHECK = """
            <!DOCTYPE html><html><head><meta charset="utf-8">
            <style>body { margin: 0 } iframe { display: block; border: 0 }</style></head>
            <body><iframe id="desktop" src="pictures/index.html" width="%d" height="6000"></iframe>
            <iframe id="phone" src="pictures/index.html" width="%d" height="6000"></iframe><pre id="out"></pre>
            <script>
            function say(lines, key, value) { lines.push(key + ' ' + encodeURIComponent(value)); }
            function check() {
              var desktop = document.getElementById('desktop').contentDocument;
              var phone = document.getElementById('phone').contentDocument;
              var lines = [];
              Array.prototype.forEach.call(desktop.images, function (img) {
                var r = img.getBoundingClientRect();
                say(lines, 'img', [img.getAttribute('src'), img.complete && img.naturalWidth > 0, img.naturalWidth,
                    img.getAttribute('width'), Math.round(r.left), Math.round(r.top), Math.round(r.width), Math.round(r.height),
                    img.width, img.alt].join(' '));
              });
              say(lines, 'name', desktop.querySelector('.name').textContent);
              say(lines, 'email', desktop.querySelector('.email').textContent);
              Array.prototype.forEach.call(desktop.querySelectorAll('figure'), function (f) {
                say(lines, 'figure', f.id + ' ' + f.querySelector('figcaption').textContent);
              });
              say(lines, 'elements', desktop.querySelectorAll('b, script, iframe, object, embed').length);
              say(lines, 'phoneWidth', phone.documentElement.scrollWidth);
              Array.prototype.forEach.call(phone.images, function (img) {
                say(lines, 'phoneImg', img.getAttribute('src') + ' ' + Math.round(img.getBoundingClientRect().right));
              });
              document.getElementById('out').textContent = lines.join('\\n');
            }
            window.addEventListener('load', check);
            </script></body></html>
            """;

    @Test
    void theBrowserShowsThePageAsWritten() throws IOException, InterruptedException {
        Chromium.require();
        try (PageFolder folder = PageFolder.withAuthor()) {
            folder.snapshot("P000", "{\"mode\": \"function plot\", \"n\": 5, \"constraints\": [], \"method\": \"recursive\","
                    + " \"probe\": 300, \"level\": 2}", Color.BLACK, Color.WHITE, Color.WHITE, Color.BLACK);
            folder.snapshot("P001", "{\"mode\": \"curve by", Color.CYAN, Color.CYAN, Color.CYAN, Color.CYAN);
            folder.snapshot("P002", "{\"mode\": \"curve by subdivision\", \"points\": [{}, {}, {}], \"levels\": 4,"
                    + " \"parametrization\": \"centripetal\"}", Color.MAGENTA, Color.MAGENTA, Color.GRAY, Color.GRAY);
            folder.snapshot("P003", "{\"mode\": \"animation\", \"keyframes\": [{}, {}], \"scheme\": \"local\", \"time\": 0.5,"
                    + " \"title\": \"Practice <1> & 2\","
                    + " \"lesson\": {\"page\": 3, \"pages\": 7, \"caption\": \"local control\"}}",
                    NEWEST);
            ProjectPage.Result result = folder.write();
            assertTrue(result.written(), result.message());
            Path check = folder.working.resolve("check.html");
            Files.writeString(check, CHECK.formatted(WIDTH, PHONE), StandardCharsets.UTF_8);
            List<String[]> found = findings(Chromium.dumpDom(check));

            List<String[]> images = of(found, "img");
            assertEquals(List.of("face.jpg", "P000.jpg", "P002.jpg", "P003.jpg", "P001.jpg"),
                    images.stream().map(img -> img[0]).toList(),
                    "the face, then the snapshots part by part (A, B, the animation, then the unreadable one)");
            for (String[] img : images) {
                assertEquals("true", img[1], img[0] + " loaded");
                assertEquals(img[3], img[2], img[0] + ": the width written is the picture's own");
                assertTrue(Integer.parseInt(img[8]) <= Integer.parseInt(img[2]), img[0] + " is shown no wider than it is");
                assertTrue(!img[9].isBlank(), img[0] + " has an alt text");
            }
            assertEquals(PageFolder.HOSTILE_NAME, only(found, "name"), "the name is text, as written");
            assertEquals("0", only(found, "elements"), "the name made no <b>, the page has no script or frame");
            assertEquals(PageFolder.EMAIL, only(found, "email"));
            List<String> figures = of(found, "figure").stream().map(f -> String.join(" ", f)).toList();
            assertEquals(4, figures.size(), figures.toString());
            assertEquals("P003 P003: animation, 2 keyframes, local cubic, at t = 0.5 s\nPractice <1> & 2\n"
                    + "lesson page 3 of 7: local control\nP003.json", figures.get(2));
            assertTrue(figures.get(1).startsWith("P002 P002: curve by subdivision, 3 points, level 4, centripetal t-values"),
                    figures.get(1));
            assertTrue(figures.get(3).startsWith("P001 P001: P001.json could not be read ("), figures.get(3));
            assertTrue(figures.get(0).startsWith("P000 P000: function plot, 5 points, recursive, pyramid at t* = 300, level 2"),
                    figures.get(0));

            assertEquals(PHONE, Integer.parseInt(only(found, "phoneWidth")), "nothing wider than a phone");
            for (String[] img : of(found, "phoneImg")) {
                assertTrue(Integer.parseInt(img[1]) <= PHONE, img[0] + " fits on a phone");
            }

            Path png = folder.working.resolve("screenshot.png");
            Chromium.screenshot(folder.pictures.resolve("index.html"), WIDTH, SCREEN_HEIGHT, png);
            assertShows(ImageIO.read(png.toFile()), images.get(3));
        }
    }

    /** The screenshot shows the newest snapshot's four quadrants where the browser laid it out. */
    private static void assertShows(BufferedImage screenshot, String[] img) {
        int left = Integer.parseInt(img[4]);
        int top = Integer.parseInt(img[5]);
        int width = Integer.parseInt(img[6]);
        int height = Integer.parseInt(img[7]);
        assertTrue(top + height <= screenshot.getHeight(), "the newest snapshot is on the first screen: " + top);
        for (int q = 0; q < NEWEST.length; q++) {
            int x = left + width * (1 + 2 * (q % 2)) / 4;
            int y = top + height * (1 + 2 * (q / 2)) / 4;
            Color seen = new Color(screenshot.getRGB(x, y));
            Color expected = NEWEST[q];
            int off = Math.max(Math.abs(seen.getRed() - expected.getRed()), Math.max(
                    Math.abs(seen.getGreen() - expected.getGreen()), Math.abs(seen.getBlue() - expected.getBlue())));
            assertTrue(off <= COLOUR_TOLERANCE, "quadrant " + q + " at (" + x + ", " + y + "): " + seen + ", not " + expected);
        }
    }

    /** The checking page's lines, each as its key and its words (decoded). */
    private static List<String[]> findings(String dom) {
        Matcher out = Pattern.compile("<pre id=\"out\">(.*?)</pre>", Pattern.DOTALL).matcher(dom);
        assertTrue(out.find() && !out.group(1).isBlank(), "the checking page wrote nothing: " + dom);
        List<String[]> found = new ArrayList<>();
        for (String line : out.group(1).split("\n")) {
            String[] keyAndValue = line.split(" ", 2);
            String value = URLDecoder.decode(keyAndValue[1], StandardCharsets.UTF_8);
            List<String> row = new ArrayList<>(List.of(keyAndValue[0]));
            // an image's nine words and its alt text; a figure's id and caption; an image's src and right edge
            int words = switch (keyAndValue[0]) {
                case "img" -> 10;
                case "figure", "phoneImg" -> 2;
                default -> 1;
            };
            row.addAll(List.of(value.split(" ", words)));
            found.add(row.toArray(String[]::new));
        }
        return found;
    }

    private static List<String[]> of(List<String[]> found, String key) {
        return found.stream().filter(row -> row[0].equals(key))
                .map(row -> java.util.Arrays.copyOfRange(row, 1, row.length)).toList();
    }

    private static String only(List<String[]> found, String key) {
        List<String[]> rows = of(found, key);
        assertEquals(1, rows.size(), key);
        return rows.get(0)[0];
    }
}
