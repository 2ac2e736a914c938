package lagrange.web;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.util.Map;
import lagrange.page.WebFolder;
import org.junit.jupiter.api.Test;

/**
 * A browser that cannot run the sketch (before Chrome 119, Firefox 120, Safari 18.2 there is no
 * WebAssembly GC) is told so in words, in place of a blank canvas: here chromium's WebAssembly
 * is taken away before the page's scripts run.
 */
class UnsupportedBrowserTest {

    @Test
    void aBrowserWithoutWebAssemblyIsToldWhatItLacks() throws IOException {
        try (WebPage page = WebPage.start(1280, 800, 1)) {
            page.driver.executeCdpCommand("Page.addScriptToEvaluateOnNewDocument",
                    Map.of("source", "delete window.WebAssembly;"));
            page.driver.get(WebPage.BUILD.toAbsolutePath().resolve("index.html").toUri().toString());
            page.waitUntil("the page to say what the browser lacks",
                    () -> Boolean.TRUE.equals(page.script("return !document.getElementById('unsupported').hidden;")));
            String said = (String) page.script("return document.getElementById('unsupported').textContent;");
            assertTrue(said.startsWith(WebFolder.UNSUPPORTED), said);
            assertTrue(said.contains("WebAssembly"), "and the browser's own reason: " + said);
            assertEquals(Boolean.TRUE, page.script("return document.getElementById('stage').hidden;"), "no blank canvas");
        }
    }
}
