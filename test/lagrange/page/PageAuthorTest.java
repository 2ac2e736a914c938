package lagrange.page;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.io.IOException;
import org.junit.jupiter.api.Test;

/** data/author.json for the page: title, name, the optional email, and what is wrong with it. */
class PageAuthorTest {

    private static PageAuthor read(String json) throws IOException {
        try (PageFolder folder = new PageFolder()) {
            if (json != null) {
                folder.author(json);
            }
            return PageAuthor.read(folder.data.toFile());
        }
    }

    @Test
    void readsTheTitleTheNameAndTheEmail() throws IOException {
        assertEquals(new PageAuthor("Projects for CS3451", "Ann LEE", "ann@example.org", ""),
                read("{\"title\": \" Projects for CS3451 \", \"name\": \"Ann LEE\", \"email\": \"ann@example.org\","
                        + " \"extra\": 1}"));
    }

    @Test
    void theEmailIsOptionalAndTheOthersHaveTheWindowsDefaults() throws IOException {
        assertEquals(new PageAuthor("Lagrange interpolation with Neville's algorithm",
                "put your name in data/author.json", "", ""), read("{}"));
        assertEquals(new PageAuthor(PageAuthor.DEFAULT_TITLE, PageAuthor.DEFAULT_NAME, "", ""), read(null), "no file");
        assertEquals(new PageAuthor(PageAuthor.DEFAULT_TITLE, "Ann", "", ""),
                read("{\"title\": \"  \", \"name\": \"Ann\", \"email\": \"\"}"), "blank is absent");
    }

    @Test
    void aFieldThatIsNoTextIsSaid() throws IOException {
        assertEquals(new PageAuthor(PageAuthor.DEFAULT_TITLE, "Ann", "", "data/author.json: \"title\" is not a text in quotes"),
                read("{\"title\": 3, \"name\": \"Ann\", \"email\": null}"));
        assertEquals(new PageAuthor(PageAuthor.DEFAULT_TITLE, PageAuthor.DEFAULT_NAME, "",
                "data/author.json: \"name\" is not a text in quotes; \"email\" is not a text in quotes"),
                read("{\"name\": [\"Ann\"], \"email\": true}"));
    }

    @Test
    void aBrokenFileIsSaid() throws IOException {
        assertEquals(new PageAuthor(PageAuthor.DEFAULT_TITLE, PageAuthor.DEFAULT_NAME, "",
                "data/author.json could not be read: is not valid JSON at character 9: '}' expected"), read("{\"a\": 1 2}"));
        assertEquals(new PageAuthor(PageAuthor.DEFAULT_TITLE, PageAuthor.DEFAULT_NAME, "",
                "data/author.json is not a JSON object {...}"), read("[\"Ann\"]"));
    }
}
