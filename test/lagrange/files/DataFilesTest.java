package lagrange.files;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.File;
import java.io.IOException;
import java.net.URI;
import java.nio.file.FileSystem;
import java.nio.file.FileSystems;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class DataFilesTest {

    @TempDir
    Path folder;

    @Test
    void theWorkingFoldersOwnDataComesFirst() throws IOException {
        Path own = Files.createDirectories(folder.resolve("data"));
        assertEquals(own.toFile(), DataFiles.folder(folder.toFile()));
    }

    @Test
    void withoutOneTheBuiltInDataIsUsedTheBuildCopiedToTheClasspath() throws IOException {
        File builtIn = DataFiles.folder(folder.toFile());
        assertTrue(new File(builtIn, DataFiles.MARKER).isFile(), builtIn + " holds author.json");
        assertArrayEquals(Files.readAllBytes(Path.of("data", "pic.jpg")),
                Files.readAllBytes(new File(builtIn, "pic.jpg").toPath()), "the shipped picture");
        assertTrue(new File(builtIn, "examples").isDirectory());
        // a data file where the folder should be is no folder of data
        Files.writeString(folder.resolve("data"), "not a folder");
        assertEquals(builtIn, DataFiles.folder(folder.toFile()));
    }

    @Test
    void eachFileIsTheUsersOwnWhereItIsThereElseTheBuiltInOne() throws IOException {
        Path own = Files.createDirectories(folder.resolve("data"));
        Path builtIn = Files.createDirectories(folder.resolve("built-in/examples"));
        Files.writeString(own.resolve("author.json"), "{\"name\": \"Ada\"}");
        Files.writeString(builtIn.resolveSibling("author.json"), "{}");
        Files.writeString(builtIn.resolveSibling("pic.jpg"), "placeholder");
        File inBuilt = builtIn.getParent().toFile();
        assertEquals(own.resolve("author.json").toFile(), DataFiles.file(own.toFile(), "author.json", inBuilt));
        assertEquals(new File(inBuilt, "pic.jpg"), DataFiles.file(own.toFile(), "pic.jpg", inBuilt),
                "a user's author.json hides not the placeholder picture");
        assertEquals(own.resolve("none.txt").toFile(), DataFiles.file(own.toFile(), "none.txt", inBuilt),
                "in neither: the user's, which the window names");
        assertEquals(own.resolve("pic.jpg").toFile(), DataFiles.file(own.toFile(), "pic.jpg", null));
        // without built-in data, never a file of the working folder's of that name
        assertEquals(own.resolve("pom.xml").toFile(), DataFiles.file(own.toFile(), "pom.xml", null));
        assertTrue(DataFiles.file(folder.resolve("nowhere").toFile(), DataFiles.MARKER).isFile(),
                "the program's own built-in data/ is found on the classpath");
    }

    @Test
    void theExamplesAreTheUsersAndTheBuiltInOnesByNameTheUsersWinning() throws IOException {
        Path own = Files.createDirectories(folder.resolve("data/examples"));
        Path builtIn = Files.createDirectories(folder.resolve("built-in/examples"));
        Files.writeString(own.resolve("2-mine.json"), "{}");
        Files.writeString(own.resolve("1-shared.json"), "{}");
        Files.writeString(own.resolve("notes.txt"), "");
        Files.createDirectories(own.resolve("3-folder.json"));
        Files.writeString(builtIn.resolve("1-shared.json"), "{}");
        Files.writeString(builtIn.resolve("0-lecture.json"), "{}");
        File data = own.getParent().toFile();
        assertEquals(List.of(builtIn.resolve("0-lecture.json").toFile(), own.resolve("1-shared.json").toFile(),
                own.resolve("2-mine.json").toFile()), DataFiles.jsonFiles(data, "examples", builtIn.getParent().toFile()));
        assertEquals(List.of(own.resolve("1-shared.json").toFile(), own.resolve("2-mine.json").toFile()),
                DataFiles.jsonFiles(data, "examples", null));
        assertEquals(List.of(), DataFiles.jsonFiles(folder.resolve("none").toFile(), "examples", null));
        File[] shipped = new File("data", "examples").listFiles((dir, name) -> name.endsWith(".json"));
        assertEquals(shipped.length, DataFiles.jsonFiles(folder.resolve("none").toFile(), "examples").size(),
                "an empty folder still has the lecture's examples");
        assertTrue(shipped.length >= 7);
    }

    @Test
    void aDataPathThatIsNotOnDiskIsTheBuiltInFile() throws IOException {
        Path builtIn = Files.createDirectories(folder.resolve("built-in/examples"));
        Files.writeString(builtIn.resolve("4.json"), "{}");
        Files.writeString(builtIn.resolveSibling("top.json"), "{}");
        File inBuilt = builtIn.getParent().toFile();
        assertEquals(new File(inBuilt, "top.json"), DataFiles.named(new File("data/top.json"), inBuilt));
        assertEquals(new File(inBuilt, "examples/4.json"), DataFiles.named(new File("data/examples/4.json"), inBuilt));
        assertEquals(new File(inBuilt, "examples/4.json"),
                DataFiles.named(new File("data/./examples/../examples/4.json"), inBuilt));
        // not under data/, absolute, data/ itself, in neither, or no built-in data: the path as given
        for (String path : new String[] {"pictures/4.json", "examples/4.json", "examples/examples/4.json", "data",
            "data/examples/5.json",
            folder.resolve("data/examples/4.json").toString()}) {
            assertEquals(new File(path), DataFiles.named(new File(path), inBuilt), path);
        }
        assertEquals(new File("data/examples/4.json"), DataFiles.named(new File("data/examples/4.json"), null));
        // a file on disk is itself, even where the built-in data has one of that path
        assertEquals(new File("data/author.json"), DataFiles.named(new File("data/author.json")));
    }

    @Test
    void builtInDataInsideAJarIsReadFromAPlainCopy() throws IOException {
        Path jar = folder.resolve("built.jar");
        try (FileSystem zip = FileSystems.newFileSystem(URI.create("jar:" + jar.toUri()), Map.of("create", "true"))) {
            Files.createDirectories(zip.getPath("/data"));
            Files.writeString(zip.getPath("/data/author.json"), "{}");
        }
        File copy = DataFiles.builtIn(URI.create("jar:" + jar.toUri() + "!/data/author.json").toURL());
        assertEquals("{}", Files.readString(new File(copy, "author.json").toPath()));
        assertNotEquals(jar.getParent().toFile(), copy.getParentFile(), "a copy, not the jar's folder");
        assertNull(DataFiles.builtIn(null));
        assertNull(DataFiles.builtIn(URI.create("jar:" + folder.resolve("none.jar").toUri() + "!/data/author.json")
                .toURL()), "an unreadable jar has none");
    }

    @Test
    void aTreeInsideAJarIsCopiedWholeToPlainFiles() throws IOException {
        Path jar = folder.resolve("built.jar");
        try (FileSystem zip = FileSystems.newFileSystem(URI.create("jar:" + jar.toUri()), Map.of("create", "true"))) {
            Files.createDirectories(zip.getPath("/data/examples"));
            Files.writeString(zip.getPath("/data/author.json"), "{\"name\": \"A. Student\"}");
            Files.writeString(zip.getPath("/data/examples/1.json"), "{}");
        }
        Path into = Files.createDirectories(folder.resolve("copy"));
        try (FileSystem zip = FileSystems.newFileSystem(jar)) {
            assertEquals(into.toFile(), DataFiles.copy(zip.getPath("/data"), into));
        }
        assertEquals("{\"name\": \"A. Student\"}", Files.readString(into.resolve("author.json")));
        assertEquals("{}", Files.readString(into.resolve("examples/1.json")));
    }
}
