package lagrange.page;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/** The addresses the explanation's links and images keep, read as a browser reads them. */
class PageUrlsTest {

    private final PageUrls urls = new PageUrls();

    @ParameterizedTest
    @CsvSource(delimiter = '|', quoteCharacter = '\'', value = {
        // address                      | as a link                    | as an image
        "drawing.jpg                    | drawing.jpg                  | drawing.jpg",
        "pics/a b.png                   | pics/a b.png                 | pics/a b.png",
        "#explanation                   | #explanation                 | #explanation",
        "?x=a:b                         | ?x=a:b                       | ?x=a:b",
        "https://example.org/a.png      | https://example.org/a.png    | ''",
        "HTTP://example.org             | HTTP://example.org           | ''",
        "mailto:ann@example.org         | mailto:ann@example.org       | ''",
        "//example.org/a.png            | //example.org/a.png          | ''",
        "\\\\example.org\\a.png         | \\\\example.org\\a.png       | ''",
        "/\\example.org/a.png          | /\\example.org/a.png        | ''",
        "\\/example.org/a.png          | \\/example.org/a.png        | ''",
        "/drawing.png                   | /drawing.png                 | /drawing.png",
        "javascript:alert(1)            | ''                           | ''",
        "JavaScript:alert(1)            | ''                           | ''",
        "' javascript:alert(1)'         | ''                           | ''",
        "'java\tscript:alert(1)'      | ''                           | ''",
        "'\u0001javascript:alert(1)'  | ''                           | ''",
        "vbscript:x                     | ''                           | ''",
        "file:///etc/passwd             | ''                           | ''",
        "data:text/html,<script>        | ''                           | ''",
        "data:image/png;base64,iVBO+/w= | ''                           | data:image/png;base64,iVBO+/w=",
        "DATA:IMAGE/JPEG;BASE64,AA==    | ''                           | DATA:IMAGE/JPEG;BASE64,AA==",
        "data:image/svg+xml;base64,AA== | ''                           | ''",
        "data:image/gif;base64,A\"B     | ''                           | ''",
        "data:image/webp,AA             | ''                           | ''",
    })
    void keepsWhatThePageAllows(String address, String link, String image) {
        assertEquals(link, urls.sanitizeLinkUrl(address), "as a link");
        assertEquals(image, urls.sanitizeImageUrl(address), "as an image");
    }

    @ParameterizedTest
    @CsvSource(delimiter = '|', quoteCharacter = '\'', value = {
        "https://x       | https",
        "' Mailto:a'   | mailto",
        "'ja\nva\rscript:x' | javascript",
        "a/b:c           | ''",
        "a?b:c           | ''",
        "a#b:c           | ''",
        "a\\b:c          | ''",
        "plain           | ''",
        "''              | ''",
    })
    void theSchemeIsWhatComesBeforeTheFirstColonOfNoPath(String address, String scheme) {
        assertEquals(scheme, PageUrls.scheme(address));
    }

    @ParameterizedTest
    @CsvSource(delimiter = '|', quoteCharacter = '\'', value = {
        "' \t a\tb \n'      | ab",
        "'\u0000\u001f x '  | x",
        "'  '               | ''",
        "x                    | x",
    })
    void aBrowserStripsControlsAndSpacesAndDropsTabsAndBreaks(String address, String read) {
        assertEquals(read, PageUrls.asBrowserReads(address));
    }
}
