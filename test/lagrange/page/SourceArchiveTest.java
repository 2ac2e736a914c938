package lagrange.page;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.net.URI;
import java.net.URL;
import java.nio.file.FileSystem;
import java.nio.file.FileSystems;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.FileTime;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.zip.ZipEntry;
import java.util.zip.ZipInputStream;
import java.util.zip.ZipOutputStream;
import org.junit.jupiter.api.Test;

/** source.zip: the project's src/, or the sources packed in the jar that runs, and nothing else. */
class SourceArchiveTest {

    /** The zip's entries as "name: text". */
    private static List<String> entries(byte[] zip) throws IOException {
        List<String> entries = new ArrayList<>();
        try (ZipInputStream in = new ZipInputStream(new ByteArrayInputStream(zip))) {
            for (ZipEntry e = in.getNextEntry(); e != null; e = in.getNextEntry()) {
                entries.add(e.getName() + ": " + new String(in.readAllBytes()).strip());
            }
        }
        return entries;
    }

    /** A jar in {@code folder} holding source/ (two files) and data/, as the build packs them. */
    private static URL jarMarker(Path folder) throws IOException {
        Path jar = folder.resolve("lagrange-neville.jar");
        URI uri = URI.create("jar:" + jar.toUri());
        try (FileSystem zip = FileSystems.newFileSystem(uri, Map.of("create", "true"))) {
            Files.createDirectories(zip.getPath("/source/lagrange/page"));
            Files.writeString(zip.getPath("/source/lagrange/page/ProjectPage.java"), "packed page");
            Files.writeString(zip.getPath("/source/lagrange/Neville.java"), "packed neville");
            Files.createDirectories(zip.getPath("/data"));
            Files.writeString(zip.getPath("/data/author.json"), "{}");
        }
        return URI.create("jar:" + jar.toUri() + "!" + SourceArchive.MARKER).toURL();
    }

    @Test
    void zipsTheProjectsSrcInPathOrder() throws IOException {
        try (PageFolder folder = new PageFolder()) {
            FileTime written = FileTime.fromMillis(1_577_836_800_000L); // 2020-01-01 00:00 UTC
            Files.setLastModifiedTime(folder.working.resolve("src/lagrange/Neville.java"), written);
            ByteArrayOutputStream zip = new ByteArrayOutputStream();
            assertEquals(2, SourceArchive.write(null, folder.working.toFile(), zip));
            assertEquals(List.of("src/lagrange/Neville.java: class Neville {}",
                    "src/lagrange/page/ProjectPage.java: class ProjectPage {}"),
                    entries(zip.toByteArray()));
            ByteArrayOutputStream again = new ByteArrayOutputStream();
            SourceArchive.write(folder.working.toUri().toURL(), folder.working.toFile(), again);
            assertArrayEquals(zip.toByteArray(), again.toByteArray(), "the same sources, the same zip; a file URL is no jar");
            try (ZipInputStream in = new ZipInputStream(new ByteArrayInputStream(zip.toByteArray()))) {
                assertEquals(written, in.getNextEntry().getLastModifiedTime(), "the file's own time");
            }
        }
    }

    @Test
    void fromAJarZipsTheSourcesPackedInIt() throws IOException {
        try (PageFolder folder = new PageFolder()) {
            URL marker = jarMarker(folder.working);
            ByteArrayOutputStream zip = new ByteArrayOutputStream();
            assertEquals(2, SourceArchive.write(marker, folder.working.toFile(), zip), "not the folder's src/");
            assertEquals(List.of("src/lagrange/Neville.java: packed neville", "src/lagrange/page/ProjectPage.java: packed page"),
                    entries(zip.toByteArray()));
            // a jar the program has open already (as it reads its data/) is read and left open
            try (FileSystem open = FileSystems.newFileSystem(URI.create(marker.toString()), Map.of())) {
                ByteArrayOutputStream second = new ByteArrayOutputStream();
                assertEquals(2, SourceArchive.write(marker, folder.working.toFile(), second));
                assertArrayEquals(zip.toByteArray(), second.toByteArray());
                assertTrue(open.isOpen());
            }
        }
    }

    @Test
    void noSourcesNoZip() throws IOException {
        try (PageFolder folder = new PageFolder()) {
            ByteArrayOutputStream zip = new ByteArrayOutputStream();
            assertEquals(0, SourceArchive.write(null, folder.data.toFile(), zip), "a folder without src/");
            Files.delete(folder.working.resolve("src/lagrange/page/ProjectPage.java"));
            Files.delete(folder.working.resolve("src/lagrange/Neville.java"));
            assertEquals(0, SourceArchive.write(null, folder.working.toFile(), zip), "an src/ without files");
            assertEquals(0, zip.size(), "nothing written");
        }
    }

    @Test
    void aLocationThatIsNoUriIsSaid() throws IOException {
        URL marker = new URL("jar:file:/a folder/x.jar!" + SourceArchive.MARKER);
        IOException e = assertThrows(IOException.class,
                () -> SourceArchive.write(marker, new java.io.File("."), OutputStream.nullOutputStream()));
        assertEquals("the program's own location cannot be read: " + marker, e.getMessage());
    }

    @Test
    void knowsItsOwnZipByItsComment() throws IOException {
        try (PageFolder folder = new PageFolder()) {
            Path ours = folder.pictures.resolve("source.zip");
            try (OutputStream out = Files.newOutputStream(ours)) {
                SourceArchive.write(null, folder.working.toFile(), out);
            }
            assertTrue(SourceArchive.isOurs(ours.toFile()));
            Path other = folder.pictures.resolve("other.zip");
            try (ZipOutputStream out = new ZipOutputStream(Files.newOutputStream(other))) {
                out.putNextEntry(new ZipEntry("src/a.java"));
            }
            assertFalse(SourceArchive.isOurs(other.toFile()), "a zip without the comment");
            Files.writeString(folder.pictures.resolve("text.zip"), "no zip");
            assertFalse(SourceArchive.isOurs(folder.pictures.resolve("text.zip").toFile()));
            assertFalse(SourceArchive.isOurs(folder.pictures.resolve("missing.zip").toFile()));
        }
    }

    @Test
    void theBuildPacksTheSourcesWhereTheMarkerSays() {
        URL packed = ProjectPage.class.getResource(SourceArchive.MARKER);
        assertTrue(packed != null, "the build copies src/ to the classpath's " + SourceArchive.FOLDER + "/ (pom.xml)");
    }
}
