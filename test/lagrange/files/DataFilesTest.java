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
