package lagrange.files;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.io.File;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class OpenOrderTest {

    @TempDir
    Path folder;

    private File make(String dir, String name) throws IOException {
        Path d = Files.createDirectories(folder.resolve(dir));
        return Files.writeString(d.resolve(name), "{}").toFile();
    }

    private static List<String> names(List<File> files) {
        return files.stream().map(f -> f.getParentFile().getName() + "/" + f.getName()).toList();
    }

    @Test
    void examplesByNameThenSnapshotsNewestFirstThenOtherJson() throws IOException {
        make("examples", "2-b.json");
        make("examples", "1-a.json");
        make("examples", "notes.txt");
        Files.createDirectories(folder.resolve("examples/folder.json"));
        make("pictures", "P009.json");
        make("pictures", "P1000.json");
        make("pictures", "P010.json");
        make("pictures", "P010.jpg");
        make("pictures", "mine.json");
        make("pictures", "a.json");
        assertEquals(List.of("examples/1-a.json", "examples/2-b.json", "pictures/P1000.json", "pictures/P010.json",
                        "pictures/P009.json", "pictures/a.json", "pictures/mine.json"),
                names(OpenOrder.files(folder.resolve("examples").toFile(), folder.resolve("pictures").toFile())));
    }

    @Test
    void examplesGivenAsFilesComeByNameWhateverTheirFolder() throws IOException {
        File pictures = Files.createDirectories(folder.resolve("pictures")).toFile();
        File b = new File("x/2-b.json");
        File a = new File("y/1-a.json");
        assertEquals(List.of(a, b), OpenOrder.files(List.of(b, a), pictures));
    }

    @Test
    void aMissingFolderHasNoFiles() throws IOException {
        File only = make("pictures", "P000.json");
        assertEquals(List.of(only), OpenOrder.files(folder.resolve("none").toFile(), only.getParentFile()));
        assertEquals(List.of(), OpenOrder.files(folder.resolve("none").toFile(), folder.resolve("neither").toFile()));
    }

    @Test
    void nextGoesOnAfterTheLastOpenedAndStartsOverAtTheEnd() {
        File a = new File("a.json");
        File b = new File("b.json");
        File c = new File("c.json");
        List<File> files = List.of(a, b, c);
        assertEquals(a, OpenOrder.next(files, null));
        assertEquals(b, OpenOrder.next(files, a));
        assertEquals(c, OpenOrder.next(files, b));
        assertEquals(a, OpenOrder.next(files, c));
        assertEquals(a, OpenOrder.next(files, new File("gone.json")));
        assertThrows(IllegalArgumentException.class, () -> OpenOrder.next(List.of(), a));
    }
}
