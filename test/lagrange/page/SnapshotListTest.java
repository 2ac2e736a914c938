package lagrange.page;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Color;
import java.io.File;
import java.io.IOException;
import java.nio.file.Files;
import java.util.List;
import org.junit.jupiter.api.Test;

/** Which files of pictures/ are snapshots, in which order, and what each entry holds. */
class SnapshotListTest {

    private static final Color[] GREY = {Color.GRAY, Color.GRAY, Color.GRAY, Color.GRAY};

    @Test
    void theSnapshotsNewestFirstByNumberNotByName() throws IOException {
        try (PageFolder folder = new PageFolder()) {
            for (String name : List.of("P002", "P010", "P1000", "P9", "P000", "P009")) {
                folder.snapshot(name, "{\"mode\": \"animation\"}", GREY);
            }
            List<String> names = SnapshotList.of(folder.pictures.toFile()).stream().map(SnapshotList.Entry::name).toList();
            assertEquals(List.of("P1000", "P010", "P9", "P009", "P002", "P000"), names);
            for (String same : List.of("P01", "P0001", "P1", "P001")) {
                folder.snapshot(same, null, GREY);
            }
            assertEquals(List.of("P1", "P01", "P001", "P0001", "P000"), SnapshotList.of(folder.pictures.toFile()).stream()
                    .map(SnapshotList.Entry::name).toList().subList(5, 10), "one number, by name, the same every time");
        }
    }

    @Test
    void onlyPicturesNamedAsSnapshotsAre() throws IOException {
        try (PageFolder folder = new PageFolder()) {
            folder.snapshot("P001", null, GREY);
            for (String other : List.of("readme-page.png", "P002.png", "p003.jpg", "P004.jpeg", "PX.jpg", "P0000000000.jpg",
                    "face.jpg", "xP005.jpg", "P006.jpg.bak")) {
                Files.writeString(folder.pictures.resolve(other), "x");
            }
            Files.createDirectories(folder.pictures.resolve("P007.jpg"));
            Files.writeString(folder.pictures.resolve("P008.json"), "{}");
            List<SnapshotList.Entry> entries = SnapshotList.of(folder.pictures.toFile());
            assertEquals(List.of("P001"), entries.stream().map(SnapshotList.Entry::name).toList());
        }
    }

    @Test
    void anEntryHoldsItsFilesCaptionAndSize() throws IOException {
        try (PageFolder folder = new PageFolder()) {
            folder.snapshot("P003", "{\"mode\": \"function plot\", \"n\": 2}", GREY);
            SnapshotList.Entry entry = SnapshotList.of(folder.pictures.toFile()).get(0);
            assertEquals(new SnapshotList.Entry("P003", "P003.jpg", "P003.json", "", List.of("function plot, 2 points"),
                    new ImageSize(300, 200)), entry);
        }
    }

    @Test
    void aPictureWithoutJsonOrWithABrokenOneIsListed() throws IOException {
        try (PageFolder folder = new PageFolder()) {
            folder.snapshot("P001", null, GREY);
            folder.snapshot("P002", "{\"mode\":", GREY);
            Files.write(folder.pictures.resolve("P003.jpg"), new byte[] {1, 2, 3});
            Files.write(folder.pictures.resolve("P003.json"), new byte[] {'{', '"', (byte) 0xC3, '"'});
            List<SnapshotList.Entry> entries = SnapshotList.of(folder.pictures.toFile());
            SnapshotList.Entry notAPicture = entries.get(0);
            assertNull(notAPicture.size());
            assertTrue(notAPicture.caption().get(0).startsWith("P003.json could not be read ("), notAPicture.caption().get(0));
            assertEquals(List.of("P002.json could not be read (is not valid JSON at character 9: the text ends too soon),"
                    + " so what it shows is unknown"), entries.get(1).caption());
            assertEquals(new SnapshotList.Entry("P001", "P001.jpg", "", "",
                    List.of("no P001.json beside this picture, so what it shows is unknown"), new ImageSize(300, 200)),
                    entries.get(2));
        }
    }

    @Test
    void aFolderThatIsNotThereHasNoSnapshots() {
        assertEquals(List.of(), SnapshotList.of(new File("no such folder here")));
    }
}
