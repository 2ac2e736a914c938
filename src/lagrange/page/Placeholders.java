package lagrange.page;

import java.io.File;
import java.io.IOException;
import java.nio.file.Files;
import java.security.MessageDigest;
import java.security.NoSuchAlgorithmException;
import java.util.ArrayList;
import java.util.HexFormat;
import java.util.List;

/**
 * Whether the student's files are still the ones the program ships: data/author.json with its
 * made-up student, data/pic.jpg with its grey silhouette. The lecture asks for "your first and
 * LAST name" and "a picture clearly showing your face" on the page and every image, so writing
 * the page says so each time (and writes it all the same, so that a first try shows the layout).
 */
final class Placeholders {

    /** The name in the shipped data/author.json. */
    static final String SHIPPED_NAME = "A. Student";
    /**
     * SHA-256 of the shipped data/pic.jpg, which .ci/placeholder-picture makes; PlaceholdersTest
     * checks it against the file, so that a new placeholder cannot pass for a student's face.
     */
    static final String SHIPPED_PICTURE_SHA256 = "e1bd6574214a12a351ec7c5be3d576e58c5a97b896a20d860b8152730a898404";

    private Placeholders() {
    }

    /** What is still the shipped placeholder, one sentence each; none when both are the student's own. */
    static List<String> of(PageAuthor author, File picture) {
        List<String> still = new ArrayList<>();
        if (author.name().equals(SHIPPED_NAME)) {
            still.add("data/" + PageAuthor.FILE + " still names the shipped placeholder, " + SHIPPED_NAME
                    + ": put your title, first and LAST name and email in it");
        }
        if (isShippedPicture(picture)) {
            still.add("data/" + ProjectPage.PICTURE + " is still the shipped silhouette: put a picture of your face there");
        }
        return still;
    }

    private static boolean isShippedPicture(File picture) {
        try {
            byte[] digest = MessageDigest.getInstance("SHA-256").digest(Files.readAllBytes(picture.toPath()));
            return HexFormat.of().formatHex(digest).equals(SHIPPED_PICTURE_SHA256);
        } catch (IOException | NoSuchAlgorithmException unreadable) { // no picture: the page says so apart
            return false;
        }
    }
}
