package lagrange.fuzz;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.code_intelligence.jazzer.junit.FuzzTest;
import java.util.ArrayList;
import java.util.List;
import java.util.regex.Pattern;
import lagrange.page.PageEntries;
import org.jsoup.Jsoup;
import org.jsoup.nodes.Attribute;
import org.jsoup.nodes.Document;
import org.jsoup.nodes.Element;
import org.junit.jupiter.api.extension.ExtendWith;

/**
 * data/author.json, any bytes, as the project page reads and shows it. Either it is read whole,
 * or its problem names the field, the character, the byte, or the bound or encoding it broke; and the page shows the title, the
 * name, the email and the problem as text, exactly, in a page whose elements and attributes are
 * those of the page of a plain author with the same parts (an email linked or not, a problem or
 * none): nothing in the file makes an element, an attribute or a link of its own.
 */
@ExtendWith(QuietReplay.class)
class AuthorFuzzTest {

    /** A problem of a field names it; the page's other problems say the whole file's ({@link Refusals}). */
    private static final Pattern FIELD = Pattern.compile("data/author\\.json: \"(title|name|email)\" .*", Pattern.DOTALL);
    private static final String UNREADABLE = "data/author.json could not be read: ";
    /** The page's own test of an address its mailto link may carry (PageHtml.ADDRESS). */
    private static final Pattern ADDRESS = Pattern.compile("[^\\s@<>\"'?#&%]+@[^\\s@<>\"'?#&%]+");

    @FuzzTest
    void authorOnThePage(byte[] file) throws Exception {
        List<String> author = Budget.within("author.json", () -> PageEntries.author(file));
        String title = author.get(0);
        String name = author.get(1);
        String email = author.get(2);
        String problem = author.get(3);
        assertTrue(problem.isEmpty() || FIELD.matcher(problem).matches()
                || problem.equals("data/author.json is not a JSON object {...}")
                || problem.startsWith(UNREADABLE) && Refusals.namesAPlaceOrABound(problem.substring(UNREADABLE.length())),
                "a problem that names nothing: " + problem);
        Document page = Jsoup.parse(PageEntries.pageOf(title, name, email, problem));
        boolean linked = ADDRESS.matcher(email).matches();
        Document plain = Jsoup.parse(PageEntries.pageOf("T", "N", email.isEmpty() ? "" : linked ? "a@b" : "a b",
                problem.isEmpty() ? "" : "P"));
        assertEquals(shape(plain), shape(page), "the page of " + author);
        assertEquals(title, page.selectFirst("h1").wholeText());
        assertEquals(name, page.selectFirst("p.name").wholeText());
        assertEquals(title + " \u2013 " + name, page.selectFirst("title").wholeText());
        if (!email.isEmpty()) {
            assertEquals(email, page.selectFirst("p.email").wholeText());
            assertEquals(linked ? "mailto:" + email : "", page.select("p.email a").attr("href"));
        }
        if (!problem.isEmpty()) {
            assertEquals(problem, page.selectFirst("header p.problem").wholeText());
        }
    }

    /** Every element in document order, with its attributes' names: the page's markup without its texts. */
    private static List<String> shape(Document page) {
        List<String> shape = new ArrayList<>();
        for (Element element : page.getAllElements()) {
            StringBuilder tag = new StringBuilder(element.normalName());
            for (Attribute attribute : element.attributes()) {
                tag.append(' ').append(attribute.getKey());
            }
            shape.add(tag.toString());
        }
        return shape;
    }
}
